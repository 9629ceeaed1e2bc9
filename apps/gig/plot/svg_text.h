// Edits of gnuplot's SVG text.
#pragma once

#include <string>
#include <vector>

#include "safe_text.h"

namespace gig::plot {

// Replaces the titles gnuplot gives its plot elements (gnuplot_plot_1, ...)
// by `labels`, in order. Throws PlotError when the counts differ.
std::string LabelPlotElements(const std::string& svg, const std::vector<std::string>& labels,
                              const std::string& name);

// The <svg> element alone (no XML declaration), every id prefixed with
// `prefix` so that several figures can live in one HTML page.
std::string InlineSvg(const std::string& svg, const std::string& prefix);

}  // namespace gig::plot
