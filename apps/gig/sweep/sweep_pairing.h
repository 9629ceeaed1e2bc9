// Paired designs in a sweep file: `pair_by` (the axis whose equal values make
// a pair: seed) and `compare` (pairs of values of the axis that tells the
// designs apart), and matching each comparison's points into pairs. Every
// problem is a ConfigError naming the key (`compare.pairs[0][1]`, `pair_by`),
// found before any point runs.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sweep_plan.h"

namespace gig::sweep {

// The keys of `compare` in its map form (docs/config.md documents them).
Schema CompareSchema();

// Reads `pair_by` and `compare` of the sweep file's root, whose axes are
// known. Returns a disabled Pairing when neither is given.
Pairing ReadPairing(const YAML::Node& root, const std::vector<Axis>& axes, const std::string& file);

// How the tables name value `value` of the compare axis: its compare.names entry, else ValueText.
std::string SideName(const SweepFile& file, std::size_t value);

// The axes a comparison is split by: group_by without the compare axis and pair_by.
std::vector<std::string> PairingStrata(const SweepFile& file);

// A value's text in the tables and messages ("none", {"plugin":"x"}).
std::string ValueText(const Json& value);

inline constexpr std::size_t kNoPoint = std::numeric_limits<std::size_t>::max();

struct MatchedPair {
  Json key;                                // the pair_by value
  std::size_t a = kNoPoint, b = kNoPoint;  // the points of either side
};
struct MatchedGroup {
  Json group;  // {stratum axis: value}
  std::vector<MatchedPair> pairs;  // in order of their first point
};

// The pairs of comparison `c` per group (groups in order of their first
// point). Throws ConfigError at pair_by when a group has two points of one
// side with the same pair_by value (another axis varies within the pair).
std::vector<MatchedGroup> MatchPairs(const SweepPlan& plan, const Comparison& c);

// Every pair of every comparison has a point of either side; else a
// ConfigError at pair_by naming the value and the missing side.
void CheckPairing(const SweepPlan& plan);

}  // namespace gig::sweep
