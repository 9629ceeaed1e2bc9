// The report page: one self-contained HTML file (no network access needed)
// with the summary, the events and their resilience, every figure (SVG
// inline, the animation as an embedded GIF) and the config as run.
#pragma once

#include <string>
#include <vector>

#include "render.h"
#include "run_data.h"

namespace gig::plot {

// A script for a report page: once loaded, <body> says how many of its
// figures (figure.gig-figure) rendered (data-figures-shown="shown/all"),
// and the console names each that did not.
extern const char* const kFigureCheckScript;

// `folder` holds the drawn figures' files.
std::string ReportHtml(const RunData& run, const std::vector<DrawnFigure>& figures, const std::string& folder);

}  // namespace gig::plot
