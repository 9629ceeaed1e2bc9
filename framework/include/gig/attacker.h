// An attacker: a follower that declares that it minimises its leader's value
// (a zero-sum adversary, e.g. a jammer) and lists its actions, so that a
// Stackelberg leader can make its response robust against all of them.
//
// BestResponse, Actions and any ValueAfter judge the state they are handed
// as its game defines it, never from raw parts of it: a leader's anticipated
// state carries the leader's own view (in the MAS game, the anticipated link
// weights), and what earlier attacks and losses removed is gone (jammed
// links, lost robots). In the MAS game that network is
// gig::mas::StateNetwork(model, state) (gig/mas/network.h).
#pragma once

#include <memory>
#include <vector>

#include "gig/follower.h"

namespace gig {

using AttackResponse = FollowerResponse;

class GIG_API Attacker : public Follower, public FiniteActionSet {
 public:
  ~Attacker() override;
  // Finite actions, zero-sum, link cuts valued by the remaining network;
  // exact unless the attacker says otherwise (a heuristic overrides
  // Properties with exact = false).
  FollowerProperties Properties() const override {
    FollowerProperties p;
    p.finite_actions = true;
    p.minimises_leader_value = true;
    p.exact = true;
    // A jammer's: it cuts links, and its value is λ₂ of the network that
    // remains (a robot or cost attacker declares its own, gig/mas/attack.h).
    p.action.items = {"links"};
    p.action.value_rule = "remaining-network";
    return p;
  }
};

}  // namespace gig
