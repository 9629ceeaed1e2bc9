#include "failure_scenarios.h"

#include <cmath>
#include <map>
#include <string>

namespace gig::mas {

WeightedScenarios WeightedFailureScenarios(const RandomFailures& failures, const State& state) {
  const FailureDistribution d = failures.Distribution(state);
  // Patterns in first-seen order, a repeated draw adding to its weight.
  std::map<std::vector<int>, std::size_t> index;
  std::vector<const FailurePattern*> kept;
  std::vector<double> weight;
  double total = 0.0;
  for (const FailurePattern& p : d.patterns.patterns) {
    total += p.weight;
    auto [it, fresh] = index.emplace(p.failed, kept.size());
    if (fresh) {
      kept.push_back(&p);
      weight.push_back(p.weight);
    } else {
      weight[it->second] += p.weight;
    }
  }
  WeightedScenarios out;
  Json weights = Json::array();
  for (std::size_t s = 0; s < kept.size(); ++s) {
    out.actions.push_back(failures.ActionOf(kept[s]->failed));
    out.weights.push_back(weight[s] / total);
    out.lambda2.push_back(kept[s]->value);
    weights.push_back(out.weights.back());
  }
  out.details = Json{{"method", d.enumerated ? "enumeration" : "monte-carlo"},
                     {"scenarios", kept.size()},
                     {"weights", weights}};
  return out;
}

WeightedScenarios FailureScenarioSet::Weighted(const State& state) const {
  return WeightedFailureScenarios(*failures_, state);
}

std::vector<std::shared_ptr<const Action>> FailureScenarioSet::Actions(const State& state) const {
  return Weighted(state).actions;
}

FollowerProperties RandomFailuresWithScenarios::Properties() const {
  FollowerProperties p = RandomFailures::Properties();
  p.reaction = true;
  return p;
}

std::shared_ptr<const Action> RandomFailuresWithScenarios::Reaction(const State& state) const {
  WeightedScenarios w = WeightedFailureScenarios(*this, state);
  std::vector<std::shared_ptr<const NetworkAttack>> attacks;
  attacks.reserve(w.actions.size());
  std::vector<double> weights;
  for (std::size_t s = 0; s < w.actions.size(); ++s)
    if (w.weights[s] > 0.0) {  // a weight lost to underflow bounds nothing
      attacks.push_back(std::dynamic_pointer_cast<const NetworkAttack>(w.actions[s]));
      weights.push_back(w.weights[s]);
    }
  const bool cvar = options().measure == RiskMeasure::kCvar;
  Json description = w.details;
  description.erase("weights");  // up to 2^m of them: the count says enough
  description["measure"] = ToString(options().measure);
  if (cvar) description["alpha"] = options().alpha;
  return std::make_shared<AttackScenarioSet>(std::move(attacks), std::move(weights),
                                             cvar ? options().alpha : 1.0, std::move(description));
}

namespace {

// Bytes per (block, variable) pair of the scenario program: the coefficient
// object (most are empty) and its column index, with what the solver makes of
// it. Measured: case 1 (8 robots) anticipating 10 failing links, 1,024
// blocks and 1,037 variables, peaked 391,600 KiB (401 MB) above the same
// run without anticipation (maximum resident set, gig run, 2 steps), 378
// bytes a pair; taken as 345 + 4 (n + 1), 381 at n = 8.
constexpr double kBytesPerPair = 345.0;

}  // namespace

MemoryPlan RandomFailuresWithScenarios::PlannedMemory() const {
  if (!anticipated_) return {};
  const int most = options().targets.MostCandidates(model());
  const double scenarios =
      most <= options().exact_up_to ? std::ldexp(1.0, most) : static_cast<double>(options().samples);
  const double n = static_cast<double>(model().num_robots());
  const bool cvar = options().measure == RiskMeasure::kCvar;
  // α_s per scenario (CVaR: z_s and η too) and at most two moves per robot.
  const double variables = (cvar ? 2.0 : 1.0) * scenarios + 1.0 + 2.0 * n;
  const auto count = [](double x) {
    return x < 1e15 ? std::to_string(static_cast<long long>(x)) : std::to_string(x);
  };
  return {{scenarios * variables * (kBytesPerPair + 4.0 * (n + 1.0)),
           "for the anticipating operator's program: " + count(scenarios) +
               " attack blocks, one per failure pattern, each with a coefficient for each of " +
               count(variables) + " variables (lower exact_up_to or samples)"},
          {8.0 * variables * variables, "for the solver's Schur complement over those variables",
           /*transient=*/true}};
}

}  // namespace gig::mas
