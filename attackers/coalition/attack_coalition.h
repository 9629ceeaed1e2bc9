// A coalition of attackers as one follower (plugin "attack-coalition"):
// several attackers of the MAS game (`attackers:`, each a follower slot of
// its own: jamming-exact, jamming-greedy, a robot attacker, ...) attack
// together, and the leader's value is λ₂ of the network that remains after
// the union of their attacks (links cut and robots removed, gig/mas/attack.h).
//
//   rule: team  its best response is the joint worst case for the leader,
//               over the product of the members' action sets (team_rule.h);
//   rule: nash  its best response is where best-response dynamics among the
//               members end (nash_rule.h).
//
// Either way a leader that anticipates it by its action set (Actions) gets
// every distinct union of the product, so `anticipation: enumerate` makes the
// leader robust against the joint worst case under both rules; scenario
// generation asks BestResponse, i.e. the rule's outcome. Every response
// records both outcomes (details: team_value, nash_value, ...).
#pragma once

#include <memory>
#include <vector>

#include "coalition_member.h"
#include "gig/attacker.h"
#include "gig/memory_estimate.h"
#include "gig/mas/mas_game.h"
#include "joint_cut.h"

namespace gig::mas {

enum class CoalitionRule { kTeam, kNash };

class AttackCoalition : public Attacker, public ActionEvaluation, public MemoryEstimate {
 public:
  AttackCoalition(std::shared_ptr<const Model> model, CoalitionRule rule,
                  std::vector<CoalitionMember> members, int max_rounds);

  // Finite actions, zero-sum; exact only under the team rule with every
  // member exact (a Nash outcome is no joint optimum); its actions hold the
  // items its members declare, valued by the remaining network.
  FollowerProperties Properties() const override;
  AttackResponse BestResponse(const State& state) const override;
  // The distinct unions of one action per member, in product order.
  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  // λ₂ of the network that remains after `action` (a NetworkAttack).
  double ValueAfter(const State& state, const Action& action) const override;
  // The members' plans, and the joint actions at the start.
  MemoryPlan PlannedMemory() const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  Json Details(const State& state, const JointOutcome& team, const JointOutcome& nash) const;

  std::shared_ptr<const Model> model_;
  CoalitionRule rule_;
  std::vector<CoalitionMember> members_;
  int max_rounds_;
  double start_joint_actions_ = 0.0;  // the product's size at the start
  double start_joint_links_ = 0.0;    // the most links of a union then
};

}  // namespace gig::mas
