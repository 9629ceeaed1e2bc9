// The network at one step seen from above: links (width ∝ weight, cross-layer
// dotted, protected marked, the follower's cut (the worst anticipated attack) dashed red, links
// jammed by an event solid red), robots by layer, spoofed and failed robots
// ringed, the robots the follower's action removes squared in red (their
// links drawn as its cut). Shared by the `network` figure and the animation's frames.
#pragma once

#include <string>

#include "figure.h"

namespace gig::plot {

// The marker of a robot the follower's action removes: an open square around
// it, apart from the layers' markers and the rings of spoofed (circle) and
// failed (cross) robots (also in the configuration figure).
inline constexpr int kAttackedRobotPoint = 4;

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
