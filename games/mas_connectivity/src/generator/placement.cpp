#include "placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace gig::mas::gen {

namespace {

// k / 10⁴ is the double nearest the decimal, which prints as that decimal.
double Rounded(double v) { return std::round(v * kPositionScale) / kPositionScale; }

std::string PlainNumber(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

std::string CannotFit(const std::vector<LayerPlan>& layers, const Box& box) {
  const double density = std::numbers::pi / std::sqrt(12.0);
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const double rho = layers[l].min_distance;
    if (rho <= 0 || layers[l].robots < 2) continue;
    const double discs = layers[l].robots * std::numbers::pi * rho * rho / 4;
    const double room = (box.Width() + rho) * (box.Height() + rho);
    if (discs > density * room)
      return "layer " + std::to_string(l + 1) + "'s " + std::to_string(layers[l].robots) +
             " robots at least " + PlainNumber(rho) + " apart need discs of area " +
             std::to_string(layers[l].robots) + " × π·(" + PlainNumber(rho) + "/2)² = " + PlainNumber(discs) +
             ", more than the densest packing fills of the box grown by " + PlainNumber(rho / 2) +
             " (" + PlainNumber(density) + " × " + PlainNumber(room) + " = " + PlainNumber(density * room) + ")";
  }
  return "";
}

Placement PlaceRobots(const std::vector<LayerPlan>& layers, double cross_min_distance,
                      const Box& box, SeededEngine& engine) {
  std::size_t total = 0;
  double reach = cross_min_distance;  // the farthest any check looks, in the plane
  for (const LayerPlan& l : layers) {
    total += static_cast<std::size_t>(l.robots);
    reach = std::max(reach, l.min_distance);
  }
  Placement out;
  out.points.reserve(total);
  std::vector<int> layer_of;
  layer_of.reserve(total);
  PointGrid grid(box.x_min, box.y_min, box.x_max, box.y_max, reach > 0 ? reach : 1.0,
                 4 * total + 16);
  const int rings = grid.RingsFor(reach);
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const LayerPlan& plan = layers[l];
    for (int k = 0; k < plan.robots; ++k) {
      bool placed = false;
      for (int draw = 0; draw < kDrawsPerRobot && !placed; ++draw) {
        Point p;
        p.x = std::clamp(Rounded(UniformReal(engine, box.x_min, box.x_max)), box.x_min, box.x_max);
        p.y = std::clamp(Rounded(UniformReal(engine, box.y_min, box.y_max)), box.y_min, box.y_max);
        p.z = plan.altitude;
        bool ok = true;
        if (reach > 0)
          grid.ForEachNear(p, rings, [&](int j) {
            const double need =
                layer_of[j] == static_cast<int>(l) ? plan.min_distance : cross_min_distance;
            if (ok && Distance(p, out.points[j]) < need) ok = false;
          });
        if (!ok) continue;
        grid.Insert(static_cast<int>(out.points.size()), p);
        out.points.push_back(p);
        layer_of.push_back(static_cast<int>(l));
        placed = true;
      }
      if (!placed) {
        out.failed_layer = static_cast<int>(l);
        out.failed_robot = k;
        return out;
      }
    }
  }
  return out;
}

}  // namespace gig::mas::gen
