// Joint actions of an attack coalition: each member's attack (links cut,
// robots removed), their union (what the coalition does together) and the
// product of the members' action sets, listed in lexicographic order of the
// members' own action lists.
#pragma once

#include <compare>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coalition_member.h"
#include "gig/mas/model.h"
#include "gig/mas/state.h"

namespace gig::mas {

using Cut = std::vector<int>;  // model link indices

// What a member does, or the coalition together: links cut and robots
// removed (model indices, ascending). A jammer's removes no robot.
struct Attack {
  Cut links;
  std::vector<int> robots;
  auto operator<=>(const Attack&) const = default;
};

// The attack of a member's action: a NetworkAttack's links and robots (no
// action: nothing). Anything else is an error naming `who`.
Attack AttackOf(const Action* action, const std::string& who);
// The union of `parts`, ascending, each link once.
Cut UnionOf(const std::vector<Cut>& parts);
// The union of `parts`: every link and every robot of any, ascending, once.
Attack JointAttackOf(const std::vector<Attack>& parts);
// `attack` as the action a leader anticipates, described by robot ids: a
// LinkCut when it removes no robot (described as its links' pairs, as a
// jammer's), else a NetworkAttack described as {links, robots}.
std::shared_ptr<const NetworkAttack> MakeAction(const Model& model, const Attack& attack);
std::shared_ptr<const LinkCut> MakeLinkCut(const Model& model, const Cut& links);
Json DescribeCut(const Model& model, const Cut& links);
Json DescribeAttack(const Model& model, const Attack& attack);
// λ₂ of the state's network after `attack` (gig/mas/attack.h, the value rule
// "remaining-network"): the coalition's value of a joint attack.
double ValueOf(const Model& model, const State& state, const Attack& attack);

// Every member's actions at `state` as attacks, in the order it lists them.
std::vector<std::vector<Attack>> MemberActionAttacks(const std::vector<CoalitionMember>& members,
                                                     const State& state);
// Calls `visit` with one attack per member for every element of the product
// of `action_sets`, the last member's index varying fastest.
void ForEachJointAction(const std::vector<std::vector<Attack>>& action_sets,
                        const std::function<void(const std::vector<Attack>&)>& visit);
// How many elements that product has.
double JointActionCount(const std::vector<std::vector<Attack>>& action_sets);

// What a rule of the coalition settles on.
struct JointOutcome {
  std::vector<Attack> parts;  // each member's attack
  Attack joint;               // their union
  double value = 0.0;         // λ₂ after `joint`
  long evaluations = 0;       // eigen-solves, the members' unit
  long joint_actions = 0;     // team: distinct unions valued
  int rounds = 0;             // nash: rounds of best responses
  bool converged = true;      // nash: a round changed no member's attack
};

}  // namespace gig::mas
