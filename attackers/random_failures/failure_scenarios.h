// The failure patterns of `random-failures` as a weighted scenario set: what
// a leader's sample-average robust program would anticipate (docs/model.md,
// "Random failures"):
//     maximise Σ_s w_s α_s   subject to   α_s ≤ λ₂ of scenario s's remaining network,
// with w_s the probability of pattern s (enumeration) or its share of the
// draws (Monte Carlo; a pattern drawn n times is one scenario of weight n/N).
//
// As a FiniteActionSet its Actions are the patterns (NetworkAttack: a
// LinkCut of the failed links, or the failed robots), in the order of
// Weighted's. It is deliberately NOT the follower's own action set: a leader
// that anticipates a set by its least value (the stackelberg concept with
// the MAS operator) would take the worst pattern, not the average, so
// `random-failures` offers none and composition refuses that anticipation.
#pragma once

#include <memory>
#include <vector>

#include "gig/follower.h"
#include "random_failures.h"

namespace gig::mas {

struct WeightedScenarios {
  std::vector<std::shared_ptr<const Action>> actions;
  std::vector<double> weights;  // sum to 1
  std::vector<double> lambda2;  // of each scenario's remaining network
  Json details;                 // {"method", "scenarios", "weights": [...]}
};

class FailureScenarioSet : public FiniteActionSet {
 public:
  explicit FailureScenarioSet(std::shared_ptr<const RandomFailures> failures)
      : failures_(std::move(failures)) {}

  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  WeightedScenarios Weighted(const State& state) const;

 private:
  std::shared_ptr<const RandomFailures> failures_;
};

}  // namespace gig::mas
