// What an attack on the MAS network is made of, and the value rule every
// attacker of the game declares (FollowerProperties::action): an action
// (NetworkAttack, state.h) holds links, robots or both, and its value is λ₂
// of the network that remains: the robots not removed, without the cut links
// and without every link of a removed robot. A removed robot is not an
// isolated vertex (its λ₂ would be 0): it is gone, as a robot lost to
// `robot-failure` is (docs/model.md §10).
#pragma once

#include <string>
#include <vector>

#include "gig/follower.h"
#include "gig/mas/network.h"

namespace gig::mas {

inline constexpr const char* kLinksItem = "links";
inline constexpr const char* kRobotsItem = "robots";
inline constexpr const char* kRemainingNetworkRule = "remaining-network";

// The declaration of an attacker that acts on links, robots or both.
ActionDeclaration AttackDeclaration(bool links, bool robots);
// Whether `declaration` is one the MAS game knows: items among "links" and
// "robots" (at least one), rule "remaining-network" or the follower's own ("").
bool IsMasAttackDeclaration(const ActionDeclaration& declaration);
bool DeclaresItem(const ActionDeclaration& declaration, const std::string& item);

// `network` after `links` are cut and `robots` removed (model indices).
NetworkOf NetworkAfterAttack(const Model& model, NetworkOf network, const std::vector<int>& links,
                             const std::vector<int>& robots);
// λ₂ of that network: the "remaining-network" value of the attack.
double Lambda2AfterAttack(const Model& model, NetworkOf network, const std::vector<int>& links,
                          const std::vector<int>& robots);

}  // namespace gig::mas
