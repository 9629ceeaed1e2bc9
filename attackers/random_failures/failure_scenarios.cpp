#include "failure_scenarios.h"

#include <map>

namespace gig::mas {

WeightedScenarios FailureScenarioSet::Weighted(const State& state) const {
  const FailureDistribution d = failures_->Distribution(state);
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
    out.actions.push_back(failures_->ActionOf(kept[s]->failed));
    out.weights.push_back(weight[s] / total);
    out.lambda2.push_back(kept[s]->value);
    weights.push_back(out.weights.back());
  }
  out.details = Json{{"method", d.enumerated ? "enumeration" : "monte-carlo"},
                     {"scenarios", kept.size()},
                     {"weights", weights}};
  return out;
}

std::vector<std::shared_ptr<const Action>> FailureScenarioSet::Actions(const State& state) const {
  return Weighted(state).actions;
}

}  // namespace gig::mas
