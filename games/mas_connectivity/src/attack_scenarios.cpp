#include "gig/mas/attack_scenarios.h"

#include <cmath>

#include "gig/error.h"

namespace gig::mas {

AttackScenarioSet::~AttackScenarioSet() = default;

AttackScenarioSet::AttackScenarioSet(std::vector<std::shared_ptr<const NetworkAttack>> scenarios,
                                     std::vector<double> weights, double tail, Json description)
    : scenarios_(std::move(scenarios)),
      weights_(std::move(weights)),
      tail_(tail),
      description_(std::move(description)) {
  if (scenarios_.empty() || scenarios_.size() != weights_.size())
    throw Error("a scenario set needs one weight per scenario, and one scenario at least");
  double total = 0.0;
  for (std::size_t s = 0; s < scenarios_.size(); ++s) {
    if (!scenarios_[s]) throw Error("a scenario set holds a null scenario");
    if (!(weights_[s] > 0.0)) throw Error("a scenario's weight must be positive");
    total += weights_[s];
  }
  if (std::abs(total - 1.0) > 1e-9) throw Error("a scenario set's weights must sum to 1");
  if (!(tail_ > 0.0 && tail_ <= 1.0)) throw Error("a scenario set's tail must be in (0, 1]");
}

}  // namespace gig::mas
