#include "failure_scenarios.h"

#include <map>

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

}  // namespace gig::mas
