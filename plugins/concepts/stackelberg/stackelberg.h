// Stackelberg subgame (plugin "stackelberg"): the leader's robust best
// response against the follower it anticipates. The leader is handed every
// action of the follower's action set (anticipation: enumerate), i.e. it
// maximises its worst case over all of them (paper Theorem 1). With
// anticipation: reaction (a follower with a continuous action set, see
// gig/reaction.h) the leader is handed the follower's reaction instead.
#pragma once

#include "gig/concept.h"
#include "gig/plugin.h"

#include <string>

namespace gig::concepts {

class Stackelberg : public SubgameConcept {
 public:
  explicit Stackelberg(std::string anticipation = "enumerate")
      : anticipation_(std::move(anticipation)) {}
  Response Respond(Player& leader, const Attacker* follower, const State& state,
                   Solver& solver) override;
  static Schema ParamSchema();

 private:
  std::string anticipation_;
};

}  // namespace gig::concepts
