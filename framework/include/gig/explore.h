// Exploring a game's equilibria (`gig explore CONFIG --starts K --seed S`):
// the game is run from its own start and from K seeded, feasible
// perturbations of it (the game's Exploration capability); the final states
// are clustered modulo the game's symmetries. Two runs end at the same
// equilibrium when their final states are within `distance_tolerance` of
// each other after the best symmetry and their final values within
// `value_tolerance`. Clustering is greedy in the order of the starts: a run
// joins the first cluster whose representative (its first run) it matches,
// else it opens a new one; so representatives are pairwise apart, and every
// member is within tolerance of its representative.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "gig/config.h"
#include "gig/registry.h"
#include "gig/runner.h"

namespace gig {

inline constexpr int kExploreFormatVersion = 1;

struct ExploreOptions {
  int starts = 8;                    // perturbed starts, besides the given one
  std::uint64_t seed = 1;            // start k uses seed + k
  double scale = 0.5;                // how far a start may move (the game's units)
  double distance_tolerance = 1e-3;  // between final states, after the best symmetry
  // Between final values. Not tighter: runs from a mirrored start end 1.5e-6
  // apart in λ₂ after 12 steps of case 1 (the solver's last digits add up).
  double value_tolerance = 1e-4;
  std::string output_dir;            // "": nothing written; else DIR/starts/<k>/ and DIR/explore.json
  RunOptions run;                    // passed to every run (its output_dir is replaced)
  std::function<void(int start, int of)> on_start;  // told before each run
};

struct ExploreReport {
  Json result;           // the explore.json document
  bool complete = true;  // every run ended without solver failures
  int stopped_by = 0;    // the signal number when a run was interrupted
};

// Throws ConfigError for a bad document or options (e.g. a game without
// Exploration, a negative tolerance), before anything runs.
ExploreReport RunExplore(const Registry& registry, const Document& document,
                         const ExploreOptions& options);

}  // namespace gig
