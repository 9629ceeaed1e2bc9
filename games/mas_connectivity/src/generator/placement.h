// Random start positions for a generated MAS network: every robot drawn
// uniformly in a box at its layer's altitude, a draw rejected when it is
// closer than a minimum distance to a robot already placed (of its layer:
// the layer's min_distance; of another: the cross-layer one, in 3-D).
#pragma once

#include <string>
#include <vector>

#include "gig/seeded_random.h"
#include "point_grid.h"

namespace gig::mas::gen {

struct Box {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double Width() const { return x_max - x_min; }
  double Height() const { return y_max - y_min; }
};

struct LayerPlan {
  int robots = 0;
  double altitude = 0;
  double min_distance = 0;
};

// Draws per robot before placement gives up.
inline constexpr int kDrawsPerRobot = 10000;
// Coordinates are rounded to steps of 1 / kPositionScale (10⁻⁴), so that the
// file is short and the distances checked are those of the numbers written.
inline constexpr double kPositionScale = 1e4;

struct Placement {
  std::vector<Point> points;  // layer by layer
  // When a robot could not be placed: its layer and its number in the layer
  // (from 0); -1 when every robot was placed.
  int failed_layer = -1;
  int failed_robot = -1;
};

// Whether the robots cannot fit at all: their discs of radius min_distance / 2
// cover more than the densest packing (π/√12 ≈ 0.9069) of the box grown by
// min_distance / 2 on every side. Returns the reason, "" when they may fit.
std::string CannotFit(const std::vector<LayerPlan>& layers, const Box& box);

Placement PlaceRobots(const std::vector<LayerPlan>& layers, double cross_min_distance,
                      const Box& box, SeededEngine& engine);

}  // namespace gig::mas::gen
