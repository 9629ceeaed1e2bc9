#include "plot_options.h"

#include <sstream>

namespace po = boost::program_options;

namespace gig::app {

namespace {

void ParseSize(const std::string& text, const char* option, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w < 64 || h < 64 || w > 10000 ||
      h > 10000)
    throw po::error(std::string("--") + option + ": expected WIDTHxHEIGHT in pixels (64 to 10000), got '" + text +
                    "'");
  width = w;
  height = h;
}

}  // namespace

void AddFigureOptions(po::options_description& opts, std::string& figures, std::string& size,
                      std::string& gif_size, PlotArgs& args) {
  opts.add_options()(
      "figures", po::value<std::string>(&figures),
      "comma-separated subset: configuration,network,connectivity,animation,resilience (default: all)")(
      "size", po::value<std::string>(&size)->default_value("1050x788"), "PNG size in pixels, WIDTHxHEIGHT")(
      "gif-size", po::value<std::string>(&gif_size)->default_value("800x600"), "animation size in pixels")(
      "frame-ms", po::value<int>(&args.figure.frame_delay_ms)->default_value(150), "animation: time per frame (ms)")(
      "unit", po::value<std::string>(&args.figure.length_unit)->default_value("m"),
      "length unit of the positions, for the axis labels");
}

void ReadFigureOptions(const std::string& figures, const std::string& size, const std::string& gif_size,
                       PlotArgs& args) {
  std::stringstream list(figures);
  for (std::string name; std::getline(list, name, ',');)
    if (!name.empty()) args.figures.push_back(name);
  ParseSize(size, "size", args.figure.png_width, args.figure.png_height);
  ParseSize(gif_size, "gif-size", args.figure.gif_width, args.figure.gif_height);
  if (args.figure.frame_delay_ms < 10) throw po::error("--frame-ms: expected at least 10");
}

}  // namespace gig::app
