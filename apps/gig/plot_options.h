// Options shared by `gig plot` and `gig report`.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "plot/figure.h"

namespace gig::app {

struct PlotArgs {
  std::string run;                   // RUN.json
  std::string output;                // -o
  std::vector<std::string> figures;  // --figures (empty: all)
  plot::FigureOptions figure;
};

// Adds --figures, --size, --gif-size, --frame-ms, --unit to `opts`.
void AddFigureOptions(boost::program_options::options_description& opts, std::string& figures,
                      std::string& size, std::string& gif_size, PlotArgs& args);

// Fills args.figures and the sizes from the option texts. Throws
// boost::program_options::error with a message naming the option.
void ReadFigureOptions(const std::string& figures, const std::string& size, const std::string& gif_size,
                       PlotArgs& args);

}  // namespace gig::app
