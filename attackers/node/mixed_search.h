// The cost attacker's optimisation: cut links and remove robots, each item
// with its own cost, at a total cost ≤ the budget, so that λ₂ of what remains
// (attack_graph.h) is smallest. Every feasible set counts, the empty one too
// (the budget is a ceiling, not a quota).
//
//   ExactMixedAttack  the optimum, by branch and bound over the cost knapsack
//                     (default) or by enumerating every feasible set; both
//                     return the same set. A set never holds a link at a
//                     robot it removes (the robot's loss already takes the
//                     link: such a set costs more and leaves the same network).
//
// Feasible: the costs, added in item order, are ≤ budget + 1e-9·max(1, budget)
// (so that 0.1 + 0.2 fits a budget of 0.3). Bounds (docs/model.md, "Robot and
// cost attacks"): for completions of j items, the concavity bound
// (1/j) Σ_q λ_min(L − j·E_q), j up to the most items the budget affords at
// their real costs; the last item tested exactly against the incumbent.
// Ties: tie_rule.h on the item keys, links (model index) before robots
// (number of links + robot index).
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "attack_graph.h"
#include "robot_search.h"

namespace gig::mas {

struct CostedGraph {
  AttackGraph graph;
  std::vector<double> link_cost;   // per model link (read for link candidates)
  std::vector<double> robot_cost;  // per model robot (read for robot candidates)
  double budget = 0.0;
};

struct MixedResult {
  AttackSet attack;
  double value = 0.0;
  double cost = 0.0;           // of the attack, added in item order
  double budget = 0.0;
  int candidates = 0;          // candidate links + candidate robots
  long eigen_solves = 0;
  long bound_evaluations = 0;
  long nodes = 0;
  long sets_evaluated = 0;     // feasible sets whose λ₂ was computed
  long sets_pruned_at = 0;     // subtrees a bound excluded
};

MixedResult ExactMixedAttack(const CostedGraph& g,
                             RemovalSearch search = RemovalSearch::kBranchAndBound);

// Calls visit(attack) for every feasible set (the empty one first), in the
// search's order, while there are at most `limit`; returns how many there
// are, or limit + 1 when there are more (then visit saw only the first).
long ForEachFeasibleAttack(const CostedGraph& g, long limit,
                           const std::function<void(const AttackSet&)>& visit);

// Whether a total `cost` fits `budget` (the tolerance above).
inline bool WithinBudget(double cost, double budget) {
  return cost <= budget + 1e-9 * std::max(1.0, budget);
}

}  // namespace gig::mas
