// A weighted set of attack scenarios, anticipated as one: a follower that is
// not an adversary (random failures, nature) reacts to a leader's move with
// a distribution over attacks on the network, and the leader maximises a
// risk measure of λ₂ over it instead of the worst case (docs/model.md §21,
// "Anticipated as a scenario set: the sample-average program"):
//     tail = 1:      the expectation  Σ_s w_s λ₂(s);
//     tail = α < 1:  CVaR_α, the mean of the worst α fraction.
// The MAS operator takes it as the follower's reaction (anticipation:
// reaction) and solves one attack LMI per scenario, each with its own α_s.
#pragma once

#include <memory>
#include <vector>

#include "gig/mas/state.h"

namespace gig::mas {

class GIG_API AttackScenarioSet : public Action {
 public:
  ~AttackScenarioSet() override;
  // `weights` are positive and sum to 1, one per scenario; 0 < tail ≤ 1.
  AttackScenarioSet(std::vector<std::shared_ptr<const NetworkAttack>> scenarios,
                    std::vector<double> weights, double tail, Json description);
  const std::vector<std::shared_ptr<const NetworkAttack>>& scenarios() const { return scenarios_; }
  const std::vector<double>& weights() const { return weights_; }
  double tail() const { return tail_; }
  Json ToJson() const override { return description_; }

 private:
  std::vector<std::shared_ptr<const NetworkAttack>> scenarios_;
  std::vector<double> weights_;
  double tail_;
  Json description_;
};

}  // namespace gig::mas
