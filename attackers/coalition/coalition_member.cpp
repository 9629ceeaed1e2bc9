#include "coalition_member.h"

#include "gig/attacker.h"
#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/slot.h"

namespace gig::mas {

std::vector<CoalitionMember> MakeMembers(const CreateContext& ctx, const std::string& key) {
  const Params& p = ctx.params;
  if (!ctx.registry) throw PluginError("attack-coalition needs the registry to create its members");
  const YAML::Node list = p.Raw(key);
  if (!list.IsSequence() || list.size() < 2)
    throw p.Error(key, "expected a list of at least two attackers, e.g. [{plugin: jamming-exact, "
                       "budget: 1}, {plugin: jamming-exact, budget: 1, targets: cross-layer}]");
  std::vector<CoalitionMember> members;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string sub = JoinPath(key, static_cast<int>(i));
    SlotSection slot = ValidateSlot(*ctx.registry, kind::kFollower, list[i],
                                    JoinPath(p.path(), sub), p.source());
    auto follower = CreateFromSlot<Follower>(*ctx.registry, kind::kFollower, slot, ctx.game);
    const FollowerNode node = ComposeFollower(follower, slot.spec->name);
    const std::string who = "'" + slot.spec->name + "'";
    if (!std::dynamic_pointer_cast<Attacker>(follower) || !node.properties.minimises_leader_value)
      throw p.ErrorAt(sub, list[i],
                      who + " is a follower but not an attacker (one that minimises its leader's "
                            "value and attacks the network); name an attacker, e.g. jamming-exact");
    const ActionDeclaration& declared = node.properties.action;
    if (!IsMasAttackDeclaration(declared) || declared.value_rule != kRemainingNetworkRule)
      throw p.ErrorAt(sub, list[i],
                      who + " does not declare attacks on the network valued by the network "
                            "that remains (FollowerProperties::action: items \"links\" and/or "
                            "\"robots\", value rule \"remaining-network\"), which the coalition "
                            "needs to join and value its members' attacks");
    if (!node.evaluation)
      throw p.ErrorAt(sub, list[i],
                      who + " cannot value a given attack (gig::ActionEvaluation), which the "
                            "coalition needs to compare a member's attacks under the Nash rule");
    members.push_back(CoalitionMember{slot.spec->name, follower, node.properties, node.action_set,
                                      node.evaluation});
  }
  return members;
}

}  // namespace gig::mas
