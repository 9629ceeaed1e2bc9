// The robot attackers (plugins "node-exact" and "node-greedy"): remove the ψ
// robots (budget, an integer ≥ 0) of the selection (robot_targets.h) whose
// loss lowers λ₂ of the remaining network the most; what is gone from the
// state (jammed links, lost robots) stays gone. Their actions hold robots
// only; their value is λ₂ of the network that remains ("remaining-network").
//   node-exact   the optimum (robot_search.h), search: branch-and-bound |
//                enumerate; both return the same robots (tie rule).
//   node-greedy  one robot at a time, each the best single removal (a
//                heuristic: exact = false); report_gap: also the exact attack.
// Actions: every ψ-subset of the candidates (ψ lowered to their number),
// listed up to kMaxListedAttacks. node-exact's branch and bound evaluates
// its previous best robots first (a warm start: the same result, faster).
#pragma once

#include <mutex>

#include "network_attacker.h"
#include "robot_search.h"

namespace gig::mas {

class RobotAttacker : public NetworkAttacker {
 public:
  RobotAttacker(std::shared_ptr<const Model> model, RobotTargets robots, int budget, bool greedy,
                RemovalSearch search, bool report_gap, std::string plugin);

  FollowerProperties Properties() const override;
  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  AttackResponse BestResponse(const State& state) const override;
  int budget() const { return budget_; }

  static Schema ExactSchema();
  static Schema GreedySchema();
  static std::unique_ptr<PluginObject> CreateExact(const CreateContext& ctx);
  static std::unique_ptr<PluginObject> CreateGreedy(const CreateContext& ctx);

 protected:
  int SpectraHeldAtOnce() const override { return budget_ + 2; }

 private:
  int budget_;
  bool greedy_;
  RemovalSearch search_;
  bool report_gap_;
  // The previous best robots (model indices): the next search's first
  // incumbent (a leader asks for responses at nearby states in turn).
  mutable std::mutex last_mutex_;
  mutable std::vector<int> last_robots_;
};

}  // namespace gig::mas
