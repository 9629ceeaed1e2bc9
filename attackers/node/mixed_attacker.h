// The cost attacker (plugin "mixed-exact"): cuts links and removes robots,
// each item at its cost (attack_costs.h), at a total cost ≤ `budget` (a real
// number ≥ 0), so that λ₂ of the remaining network is smallest
// (mixed_search.h: every feasible set, the empty one too). Links from
// `targets` (as jamming-exact's: never protected ones), robots from the
// selection of robot_targets.h. Link lengths are those of the state's
// positions. Its actions hold links and robots; its value is λ₂ of what
// remains. Actions: every feasible set, listed up to kMaxListedAttacks.
#pragma once

#include "attack_costs.h"
#include "mixed_search.h"
#include "network_attacker.h"
#include "target_set.h"

namespace gig::mas {

class MixedAttacker : public NetworkAttacker {
 public:
  MixedAttacker(std::shared_ptr<const Model> model, RobotTargets robots, TargetSpec links,
                AttackCosts costs, double budget, RemovalSearch search);

  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  AttackResponse BestResponse(const State& state) const override;
  // The state's network with every candidate's cost.
  CostedGraph CostedGraphOf(const MasState& state, const NetworkOf& net) const;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  TargetSpec links_;
  AttackCosts costs_;
  double budget_;
  RemovalSearch search_;
};

}  // namespace gig::mas
