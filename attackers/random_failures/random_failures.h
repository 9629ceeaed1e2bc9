// Random failures (plugin "random-failures"): each link (`of: links`) or each
// robot (`of: robots`) of a target set fails independently with probability
// p. Not an adversary: nature. Its value is a risk measure of λ₂ of the
// network that remains (gig::mas::Lambda2AfterAttack: a failed robot is
// removed, not isolated): `measure: expected` (the default), `quantile` (the
// lower α-quantile) or `cvar` (the mean of the worst α fraction),
// risk_measure.h.
//
// Computed over all 2^m failure patterns of the m items that may fail at the
// state (each weighted by its probability, those of probability 0 skipped)
// when m ≤ `exact_up_to`, else over `samples` Monte Carlo draws from `seed`,
// with a `confidence` interval in the response's details
// (monte_carlo_interval.h). The same state gives the same draws: steps and
// designs are compared under common random numbers.
//
// What it declares (FollowerProperties):
//   - minimises_leader_value = false: nature does not choose its patterns
//     against the leader;
//   - finite_actions = false: its value is not the least over a set of
//     actions, so a leader cannot anticipate it by its action set (min over
//     the patterns would be the worst case, not the measure): composition
//     refuses `anticipation: scenarios | enumerate`. The patterns are
//     offered as a weighted scenario set instead (failure_scenarios.h): with
//     measure expected or cvar, Create makes a RandomFailuresWithScenarios,
//     whose reaction (anticipation: reaction) is that set, for the MAS
//     operator's sample-average program (docs/model.md §21); under
//     `anticipates`, measure: quantile is a config error (not concave);
//   - exact = true when every state is enumerated (the most items that may
//     fail ≤ exact_up_to), false when its value may be a Monte Carlo estimate;
//   - action: items "links" or "robots", value rule "" (its own value, a
//     risk measure, never recomputed from one action).
// Its best response's action is a real failure pattern whose remaining λ₂
// is the value for `quantile` (the pattern at the quantile), and null for
// `expected` and `cvar` (no single pattern has that value).
#pragma once

#include <cstdint>
#include <memory>

#include "failure_patterns.h"
#include "failure_targets.h"
#include "gig/follower.h"
#include "gig/follower_words.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/state.h"
#include "gig/plugin.h"
#include "risk_measure.h"

namespace gig::mas {

struct RandomFailuresOptions {
  FailureTargets targets;
  double p = 0.0;
  RiskMeasure measure = RiskMeasure::kExpected;
  double alpha = 0.05;  // quantile and cvar
  int exact_up_to = 16;
  int samples = 1000;
  std::uint64_t seed = 1;
  double confidence = 0.95;
};

// The patterns a state's value is computed over, and how.
struct FailureDistribution {
  bool enumerated = true;
  std::vector<int> items;  // the candidates at the state
  FailurePatterns patterns;
};

class RandomFailures : public Follower, public FollowerOutcomeWords {
 public:
  RandomFailures(std::shared_ptr<const Model> model, RandomFailuresOptions options);

  FollowerProperties Properties() const override;
  // "expected under random link failures (p = 0.05)", "at the lower 5 %
  // quantile under ...", "CVaR 5 % under ...": what its value is.
  std::string OutcomeWords() const override;
  FollowerResponse BestResponse(const State& state) const override;

  // The failure patterns at `state` (enumerated or drawn) with λ₂ of each
  // remaining network.
  FailureDistribution Distribution(const State& state) const;
  // A pattern as the game's action: a LinkCut of the failed links, or a
  // NetworkAttack of the failed robots; described as a jammer's cut
  // ([[id, id], ...]) or as the robot attackers' ({"robots": [id, ...]}).
  std::shared_ptr<const NetworkAttack> ActionOf(const std::vector<int>& failed) const;

  const RandomFailuresOptions& options() const { return options_; }
  const Model& model() const { return *model_; }

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Model> model_;
  RandomFailuresOptions options_;
};

}  // namespace gig::mas
