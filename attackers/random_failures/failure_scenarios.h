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
// `random-failures` offers none: its patterns are anticipated as its reaction
// instead, an AttackScenarioSet (RandomFailuresWithScenarios, below).
#pragma once

#include <memory>
#include <vector>

#include "gig/follower.h"
#include "gig/mas/attack_scenarios.h"
#include "gig/memory_estimate.h"
#include "random_failures.h"

namespace gig::mas {

struct WeightedScenarios {
  std::vector<std::shared_ptr<const Action>> actions;
  std::vector<double> weights;  // sum to 1
  std::vector<double> lambda2;  // of each scenario's remaining network
  Json details;                 // {"method", "scenarios", "weights": [...]}
};

// The weighted patterns of `failures` at `state`: a pattern drawn n times is
// one scenario of weight n/N.
WeightedScenarios WeightedFailureScenarios(const RandomFailures& failures, const State& state);

class FailureScenarioSet : public FiniteActionSet {
 public:
  explicit FailureScenarioSet(std::shared_ptr<const RandomFailures> failures)
      : failures_(std::move(failures)) {}

  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  WeightedScenarios Weighted(const State& state) const;

 private:
  std::shared_ptr<const RandomFailures> failures_;
};

// `random-failures` with measure expected or cvar, which a leader can
// anticipate (anticipation: reaction): its reaction to any move is the
// scenario set of its patterns at the state, with the measure's tail (1 for
// the expectation, α for CVaR_α). The MAS operator solves the sample-average
// program over it (docs/model.md §21). Not for measure: quantile, whose value
// is not concave in the move (Create refuses it under `anticipates`).
//
// Anticipated, it plans the memory of the leader's program (MemoryEstimate):
// S blocks, each with a coefficient per variable (gig::LmiBlock), and S
// variables or more, so about S² entries, most of them empty; composition
// refuses a pattern count that would not fit (e.g. 2^16 patterns).
class RandomFailuresWithScenarios final : public RandomFailures,
                                          public ReactionFunction,
                                          public MemoryEstimate {
 public:
  // `anticipated`: under `anticipates` (a leader builds its program from the
  // reaction), not under `assess` or `compare`.
  RandomFailuresWithScenarios(std::shared_ptr<const Model> model, RandomFailuresOptions options,
                              bool anticipated = false)
      : RandomFailures(std::move(model), std::move(options)), anticipated_(anticipated) {}
  FollowerProperties Properties() const override;
  std::shared_ptr<const Action> Reaction(const State& state) const override;
  MemoryPlan PlannedMemory() const override;

 private:
  bool anticipated_;
};

}  // namespace gig::mas
