// A sweep's points: the combinations of its axes, each point's config
// document (the base config with the point's values set, or a generator's
// document for its seed), and the check of every point before any runs.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gig/config.h"
#include "gig/generator.h"
#include "gig/registry.h"
#include "sweep_file.h"

namespace gig::sweep {

struct Point {
  std::size_t index = 0;
  std::string id;                  // p0007-1a2b3c4d: the index, then a hash of the axis values
  std::vector<std::size_t> value;  // per axis, the index of its value
  Json axes;                       // {axis name: value}
};

struct SweepPlan {
  SweepFile file;
  std::vector<Point> points;
};

// Expands the axes (product: the last axis varies fastest; zip: the i-th
// values together; repeat innermost), and checks that every comparison's
// pairs have a point of either side (CheckPairing, sweep_pairing.h).
SweepPlan MakePlan(SweepFile file);

// Makes points' documents. Holds the base config (read once) or the generator.
class PointMaker {
 public:
  // Throws ConfigError for a base config that cannot be read or a generator
  // section that is bad (a generator axis's value: located at that value;
  // a generator axis naming no key of the generator: at the axis), PluginError
  // for a generator that cannot be made.
  PointMaker(const SweepPlan& plan, const Registry& registry);
  // The point's config document. Throws ConfigError located at the axis
  // value (sweep file, line, `set.PATH[k]`) when a value cannot be set.
  // `warnings` (when given) gets the generator's warnings about the network
  // it made (GenerationNotes starting "warning: ": frozen players, every
  // solve degenerate), but not those a `set` axis overrides: a degenerate
  // one when an axis sets a player's `anticipates`, a frozen one when an
  // axis sets a `formulation`.
  Document Make(const Point& point, std::vector<std::string>* warnings = nullptr) const;

 private:
  const SweepPlan& plan_;
  Document base_;
  // One generator per combination of the generator axes' values (their value
  // indices, in axis order; {} without generator axes).
  std::map<std::vector<std::size_t>, std::shared_ptr<Generator>> generators_;
  std::vector<std::size_t> GeneratorValues(const Point& point) const;
};

// The point's config as run (every default filled in) and its hash: FNV-1a
// of its JSON text. A run.json whose `config` has this hash is this point's.
struct CheckedPoint {
  std::string config_hash;
  Json config;
  Json plugins;
  std::vector<std::string> warnings;  // the generator's, about this point's network
  std::string follower_words;         // follower_value in the assessor's words (follower_words.h)
};
std::string ConfigHash(const Json& config_as_run);

// Composes every point (nothing is solved) so that a bad axis fails before
// any point runs. A ConfigError about a key an axis sets is reported at that
// axis's value in the sweep file. Throws ConfigError or PluginError.
std::vector<CheckedPoint> CheckPoints(const SweepPlan& plan, const PointMaker& maker, const Registry& registry);
// The same check of one point.
CheckedPoint CheckPoint(const SweepPlan& plan, const PointMaker& maker, const Registry& registry, const Point& p);

}  // namespace gig::sweep
