// Capability of a Player that leads a follower that is a game
// (gig/leader_decisions.h) and computes its decision itself (config:
// anticipates: {concept: stackelberg, response: plugin, follower: {concept:
// ...}}), e.g. a finite leader's optimal mixed commitment by one LP per
// pure profile of its followers. The stackelberg concept then plays the
// subgame after that decision, as after an enumerated one, and the leader's
// value is its CertifiableValue where that play ends.
#pragma once

#include <string>

#include "gig/concept.h"
#include "gig/game_node.h"
#include "gig/solver.h"

namespace gig {

class GIG_API SubgameDecision {
 public:
  virtual ~SubgameDecision();
  // Why it cannot lead `game` ("" when it can): asked once at composition,
  // which refuses the config at the leader's `anticipates.follower`.
  virtual std::string Refuses(const GameNode& /*game*/) const { return ""; }
  // Whether Decide's decision is the best there is against `game` (gig
  // verify then calls the leader's ε exact, as for enumerated decisions).
  virtual bool Exact() const { return false; }
  // The decision it commits to in `state`, anticipating `game`, solved with
  // `solver`: Response::move the decision, value the leader's value it
  // expects after the game's play, details what it recorded. A status that
  // is not usable: the leader stays, and the response is that failure.
  virtual Response Decide(const GameNode& game, const State& state, Solver& solver) const = 0;
};

}  // namespace gig
