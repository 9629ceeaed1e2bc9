// Optional capability of a Game, for `gig explore`: seeded, feasible
// perturbations of the start, and a distance between two final states that
// ignores the game's symmetries, so that runs ending at the same equilibrium
// (up to those symmetries) are counted as one.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "gig/plugin_object.h"

namespace gig {

class GIG_API Exploration {
 public:
  virtual ~Exploration();
  // The `model` section (as run, every default filled in) with its start
  // moved at random by at most `scale`, the same for the same seed, and
  // feasible: every constraint the start met still holds. Throws
  // ConfigError when no such start is found.
  virtual nlohmann::ordered_json PerturbedModel(const nlohmann::ordered_json& model,
                                                std::uint64_t seed, double scale) const = 0;
  // The distance between the states recorded in two steps of run.json (the
  // game's Describe), after the symmetry that brings them closest.
  virtual double DistanceModuloSymmetry(const nlohmann::ordered_json& step_a,
                                        const nlohmann::ordered_json& step_b) const = 0;
  // What the symmetries are, for the record ("rigid motions of the plane").
  virtual std::string Symmetries() const = 0;
};

}  // namespace gig
