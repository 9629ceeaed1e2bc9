// A follower whose action set is continuous (a firm's quantity) cannot be
// enumerated as Attacker::Actions asks. A leader anticipates such a follower
// through its reaction instead: the follower's best response as a function of
// the leader's decision, handed over as an Action of the game family (which
// the family's leader understands, e.g. the follower's first-order condition
// to embed in the leader's program). An Attacker plugin that is also a
// ReactiveFollower can be anticipated with `anticipation: reaction`.
#pragma once

#include <memory>

#include "gig/game.h"

namespace gig {

class GIG_API ReactiveFollower {
 public:
  virtual ~ReactiveFollower();
  // The follower's reaction to whatever its leader does, the rest of `state`
  // held fixed.
  virtual std::shared_ptr<const Action> Reaction(const State& state) const = 0;
};

}  // namespace gig
