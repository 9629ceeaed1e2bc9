// Capabilities of a Player that leads a subgame (a follower that is a game,
// config: anticipates: {concept: stackelberg, follower: {concept: nash, ...}}):
// the decisions it can commit to, which the leader's response method tries
// one by one, playing the subgame after each (gig/game_node.h). The leader's
// value after a decision and the subgame's play is its CertifiableValue.
//   - FiniteDecisions: a finite list (response: enumerate), e.g. the C(m, k)
//     ways to harden k links;
//   - ContinuousDecisions: a point of a box (response: local), e.g. a firm's
//     quantity.
#pragma once

#include <memory>
#include <vector>

#include "gig/game.h"

namespace gig {

class GIG_API FiniteDecisions {
 public:
  virtual ~FiniteDecisions();
  // Every decision the leader may take in `state`, in a fixed order (ties
  // between equally good decisions go to the first); an empty list: none.
  virtual std::vector<std::shared_ptr<const Move>> Decisions(const State& state) const = 0;
};

class GIG_API ContinuousDecisions {
 public:
  virtual ~ContinuousDecisions();
  struct Box {
    std::vector<double> lower, upper;  // finite, lower[i] <= upper[i]
  };
  // Where the leader may move in `state`, and where it is now (inside the box).
  virtual Box Bounds(const State& state) const = 0;
  virtual std::vector<double> Current(const State& state) const = 0;
  // The move that puts the leader at `x` (inside Bounds(state)).
  virtual std::shared_ptr<const Move> MoveTo(const State& state,
                                             const std::vector<double>& x) const = 0;
};

}  // namespace gig
