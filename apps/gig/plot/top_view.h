// The network at one step seen from above: links (width ∝ weight, cross-layer
// dotted, protected marked, the follower's cut (the worst anticipated attack) dashed red, links
// jammed by an event solid red), robots by layer, spoofed and failed robots
// ringed. Shared by the `network` figure and the animation's frames.
#pragma once

#include <string>

#include "figure.h"

namespace gig::plot {

struct Bounds {
  double x0, x1, y0, y1;
};

// x-y bounds of the robots over the steps [first, last], with a margin.
Bounds PlaneBounds(const RunData& run, std::size_t first, std::size_t last);

// Adds the data blocks (named with `tag`) to `data` and the elements to `b`;
// the legend lists the kinds of links of this step or, with `run_legend`, of the run.
// `dashes`: the terminal draws dash patterns (not GIF).
void AddTopView(const RunData& run, std::size_t step_index, const std::string& tag, bool run_legend, bool dashes,
                std::string& data, ScriptBuilder& b);

// Axis settings for a top view within `bounds`.
std::string TopViewAxes(const Bounds& bounds, const FigureOptions& opt);

}  // namespace gig::plot
