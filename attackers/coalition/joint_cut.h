// Joint actions of an attack coalition: each member's cut, their union (the
// links the coalition cuts together) and the product of the members' action
// sets, listed in lexicographic order of the members' own action lists.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coalition_member.h"
#include "gig/mas/model.h"
#include "gig/mas/state.h"

namespace gig::mas {

using Cut = std::vector<int>;  // model link indices

// The links of a member's action: a LinkCut's (no action: none). Anything
// else is an error naming `who`: a coalition's members cut links.
Cut CutOf(const Action* action, const std::string& who);
// The union of `parts`, ascending, each link once.
Cut UnionOf(const std::vector<Cut>& parts);
// `links` as the action a leader anticipates, described by robot ids.
std::shared_ptr<const LinkCut> MakeLinkCut(const Model& model, const Cut& links);
Json DescribeCut(const Model& model, const Cut& links);

// Every member's actions at `state` as cuts, in the order it lists them.
std::vector<std::vector<Cut>> MemberActionCuts(const std::vector<CoalitionMember>& members,
                                               const State& state);
// Calls `visit` with one cut per member for every element of the product of
// `action_sets`, the last member's index varying fastest.
void ForEachJointAction(const std::vector<std::vector<Cut>>& action_sets,
                        const std::function<void(const std::vector<Cut>&)>& visit);
// How many elements that product has.
double JointActionCount(const std::vector<std::vector<Cut>>& action_sets);

// What a rule of the coalition settles on.
struct JointOutcome {
  std::vector<Cut> parts;  // each member's cut
  Cut links;               // their union
  double value = 0.0;      // λ₂ without `links`
  long evaluations = 0;    // eigen-solves, the members' unit
  long joint_actions = 0;  // team: distinct unions valued
  int rounds = 0;          // nash: rounds of best responses
  bool converged = true;   // nash: a round changed no member's cut
};

}  // namespace gig::mas
