// Stackelberg subgame (plugin "stackelberg"): the leader's robust best
// response against the follower it anticipates. The leader is handed every
// action of the follower's action set (anticipation: enumerate), i.e. it
// maximises its worst case over all of them (paper Theorem 1).
#pragma once

#include "gig/concept.h"
#include "gig/plugin.h"

namespace gig::concepts {

class Stackelberg : public SubgameConcept {
 public:
  Response Respond(Player& leader, const Attacker* follower, const State& state,
                   Solver& solver) override;
  static Schema ParamSchema();
};

}  // namespace gig::concepts
