// A sweep file (`gig sweep SWEEP.yaml`): which config the points start from
// (a base config file or a generator), its axes and how they combine, and
// what to aggregate. Read and checked here; every problem is a ConfigError
// naming the sweep file, the line and the key path (`set.game.players[0].max_move[2]`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/params.h"

namespace gig::sweep {

// The most points one sweep may have (product grids grow fast).
inline constexpr std::size_t kMaxPoints = 100000;

struct Axis {
  enum class Kind { kSet, kSeed, kRepeat };
  Kind kind = Kind::kSet;
  std::string name;   // its column: the config path, "seed" or "repeat"
  std::string path;   // the config path it sets ("" for a generator's seed, a generator key and repeat)
  // A key of the sweep file's generator section (`set: {generator.robots: ...}`):
  // each value replaces that key before the point's instance is generated.
  std::string generator_key;
  std::vector<YAML::Node> values;  // as written (seeds and repeats: integers)
  std::vector<int> lines;          // the line of each value in the sweep file (-1: none)
  std::string where;               // its key path in the sweep file
  int line = -1;
  // One label per value, in the values' order (the sweep file's `labels:`),
  // or none: what the progress line and the tables show for a value.
  std::vector<std::string> labels;
};

// A paired comparison: two values of the compare axis, sides a and b; its
// differences are a − b, one per value of the pair_by axis.
struct Comparison {
  std::size_t a = 0, b = 0;  // indices of the sides among the compare axis's values
  std::string where;         // its key path in the sweep file (compare.pairs[0])
  int line = -1;
};

// Paired designs (`pair_by`, `compare`); off when pair_by is empty.
struct Pairing {
  std::string pair_by;    // the axis whose equal values make a pair (seed)
  int pair_by_line = -1;
  std::string axis;       // the axis whose values the comparisons name
  std::vector<std::string> names;  // a short name per value of the axis (compare.names), or none
  std::vector<Comparison> comparisons;
  int resamples = 10000;  // bootstrap resamples of the median difference
  std::uint64_t seed = 1; // the bootstrap's mt19937_64 seed
  bool enabled() const { return !pair_by.empty(); }
};

struct SweepFile {
  std::string file;           // the sweep file as given
  std::string config;         // the base config, resolved against the sweep file's folder ("" with a generator)
  YAML::Node generator;       // the generator section ({plugin: ..., ...}); null with a base config
  int generator_line = -1;
  std::vector<Axis> axes;     // set axes in file order, then seeds, then repeat (when > 1)
  bool zip = false;           // combine: zip (else product)
  int repeat = 1;
  std::vector<std::string> group_by;  // axis names
  std::vector<std::string> metrics;   // row metrics aggregated
  Pairing pairing;
  Json as_run;                // the sweep file as read, defaults filled in
};

// The metrics a row records (sweep.csv's columns after the axes).
const std::vector<std::string>& RowMetrics();

// The schema of a sweep file's top level (also what docs/config.md documents).
Schema SweepSchema();

// Reads and checks `path`. Throws ConfigError (exit status 2).
SweepFile LoadSweepFile(const std::string& path);

}  // namespace gig::sweep
