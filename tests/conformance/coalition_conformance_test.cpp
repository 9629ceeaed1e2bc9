// attack-coalition against the attacker and follower conformance kits. Its
// cut is the union of one cut per member: here 1 or 2 distinct links (two
// members of budget 1, which may cut the same link). With two members that
// may cut the same links, the team's worst case is the exact ψ = 2 attack,
// which is no worse for the attacker than greedy; with a member restricted
// to cross-layer links, or under the Nash rule, no such comparison holds.
#include "gig/testing/mas_gtest.h"

namespace {

std::string OneOrTwoLinks(const gig::mas::Model&, const gig::mas::LinkCut& cut) {
  const std::size_t n = cut.links().size();
  return n == 1 || n == 2 ? "" : "it cuts " + std::to_string(n) + " links, not 1 or 2";
}

constexpr const char* kSameTargets =
    "{rule: team, attackers: [{plugin: jamming-exact, budget: 1}, {plugin: jamming-exact, "
    "budget: 1}]}";
constexpr const char* kCrossLayerSecond =
    "{rule: team, attackers: [{plugin: jamming-exact, budget: 1}, {plugin: jamming-exact, "
    "budget: 1, targets: cross-layer}]}";
constexpr const char* kNash =
    "{rule: nash, attackers: [{plugin: jamming-exact, budget: 1}, {plugin: jamming-greedy, "
    "budget: 1, targets: cross-layer}]}";

}  // namespace

GIG_ATTACKER_CONFORMANCE(CoalitionTeam, "attack-coalition", kSameTargets,
                         {.action_rule = OneOrTwoLinks})
GIG_ATTACKER_CONFORMANCE(CoalitionTeamCrossLayer, "attack-coalition", kCrossLayerSecond,
                         {.claims_best_response = false, .action_rule = OneOrTwoLinks})
GIG_ATTACKER_CONFORMANCE(CoalitionNash, "attack-coalition", kNash,
                         {.claims_best_response = false, .action_rule = OneOrTwoLinks})
GIG_FOLLOWER_CONFORMANCE(CoalitionTeamOnMas, ::gig::testing::MasFixture(), "attack-coalition",
                         kCrossLayerSecond)
GIG_FOLLOWER_CONFORMANCE(CoalitionNashOnMas, ::gig::testing::MasFixture(), "attack-coalition",
                         kNash)
