// Seeded scaled instances of the secure connectivity game, as YAML configs:
// `layers` layers of n/layers robots each (altitudes 0, 1.2, 2.4, ...), seeded
// positions at least 0.6 apart within a layer (ρ = 0.5 everywhere), links
// `complete` (within and across layers) or `disk` (every pair within 2.5 of
// each other, in 3-D), the paper's weight, formulation linearized, one player
// per layer (or only the lowest layer's: `players_all = false`) anticipating
// jamming-exact with budget ψ by scenario generation. Shared by
// bench_scale.cpp and gig_scale_config (which prints one, for `gig run`).
#pragma once

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace gig::bench {

struct ScaleInstance {
  int robots = 30;
  int layers = 3;
  bool disk = false;       // else complete
  int budget = 1;          // ψ
  bool players_all = true;  // one player per layer; false: the lowest layer's only
  // Robots per unit area of a layer's box for disk graphs (about 10–15
  // neighbours each); complete graphs use a fixed 4 × 3 box per 10 robots.
  double disk_density = 0.45;
  unsigned seed = 2026;
  std::string solver;       // the `solver:` section, e.g. "csdp"; empty: the default (auto)
};

struct Point {
  double x, y, z;
};

inline std::vector<std::vector<Point>> ScalePositions(const ScaleInstance& in) {
  std::mt19937 rng(in.seed);
  const int per_layer = in.robots / in.layers;
  const double area = in.disk ? per_layer / in.disk_density : 1.2 * per_layer;
  const double w = std::sqrt(area * 4.0 / 3.0), h = area / w;
  std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, h);
  std::vector<std::vector<Point>> out(in.layers);
  for (int l = 0; l < in.layers; ++l)
    while (static_cast<int>(out[l].size()) < per_layer) {
      const Point p{ux(rng), uy(rng), 1.2 * l};
      bool ok = true;
      for (const Point& q : out[l]) ok = ok && (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) >= 0.36;
      if (ok) out[l].push_back(p);
    }
  return out;
}

inline const char* kLayerNames[] = {"l0", "l1", "l2", "l3", "l4", "l5", "l6", "l7", "l8", "l9"};

// The YAML config; `links` receives the number of links.
inline std::string ScaleConfig(const ScaleInstance& in, int* links = nullptr) {
  const auto pos = ScalePositions(in);
  auto near = [](const Point& a, const Point& b) {
    return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z) <= 6.25;
  };
  int count = 0;
  std::ostringstream c;
  c.precision(10);
  c << "model:\n  game: mas-connectivity\n  weight: {plugin: exponential-decay}\n  layers:\n";
  for (int l = 0; l < in.layers; ++l) {
    const auto& r = pos[l];
    c << "    - name: " << kLayerNames[l] << "\n      altitude: " << 1.2 * l
      << "\n      min_distance: 0.5\n      robots: [";
    for (size_t k = 0; k < r.size(); ++k) c << (k ? ", " : "") << "[" << r[k].x << ", " << r[k].y << "]";
    c << "]\n      links: ";
    if (!in.disk) {
      c << "complete\n";
      count += static_cast<int>(r.size() * (r.size() - 1) / 2);
      continue;
    }
    c << "[";
    bool first = true;
    for (size_t a = 0; a < r.size(); ++a)
      for (size_t b = a + 1; b < r.size(); ++b)
        if (near(r[a], r[b])) {
          c << (first ? "" : ", ") << "[" << a + 1 << ", " << b + 1 << "]";
          first = false;
          ++count;
        }
    c << "]\n";
  }
  c << "  cross_layer:\n    min_distance: 0.5\n    links: ";
  if (!in.disk) {
    c << "complete\n";
    for (int l = 0; l < in.layers; ++l)
      for (int m = l + 1; m < in.layers; ++m) count += static_cast<int>(pos[l].size() * pos[m].size());
  } else {
    c << "[";
    bool first = true;
    for (int l = 0; l < in.layers; ++l)
      for (int m = l + 1; m < in.layers; ++m)
        for (size_t a = 0; a < pos[l].size(); ++a)
          for (size_t b = 0; b < pos[m].size(); ++b)
            if (near(pos[l][a], pos[m][b])) {
              c << (first ? "" : ", ") << "[" << kLayerNames[l] << "." << a + 1 << ", " << kLayerNames[m]
                << "." << b + 1 << "]";
              first = false;
              ++count;
            }
    c << "]\n";
  }
  c << "game:\n  concept: nash\n  schedule: {max_steps: 1}\n  players:\n";
  for (int l = 0; l < (in.players_all ? in.layers : 1); ++l)
    c << "    - name: P" << l << "\n      plugin: mas-operator\n      controls: [" << kLayerNames[l]
      << "]\n      formulation: linearized\n      anticipates:\n        concept: stackelberg\n"
      << "        follower: {plugin: jamming-exact, budget: " << in.budget << "}\n";
  if (!in.solver.empty()) c << "solver: {plugin: " << in.solver << "}\n";
  if (links) *links = count;
  return c.str();
}

}  // namespace gig::bench
