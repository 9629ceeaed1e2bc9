// Nash best-response dynamics (plugin "nash", the paper's Algorithm 1).
//
// Steps k = 1, 2, ...: a player is due at step k when k is a multiple of its
// period. A due player whose last update moved nothing (≤ `tolerance`, and
// its solve succeeded) and who finds the state as it left it (no coordinate
// changed by more than `tolerance`) would solve the same problem again, so it
// stays; otherwise it computes its best response in its own subgame. Order
// `sequential`: due players update one after another, in config order, each
// seeing the previous one's move; `simultaneous`: all respond to the same
// state and their moves are applied together. The run stops at a fixed
// point (after max(period) steps, no robot moved more than `tolerance` over
// any player's period) or at `max_steps`. Realised events act at the start
// of their steps (before the updates) and, where they need to, after them;
// the run does not stop at a fixed point while an event is still to come.
// With `safeguard: true` every step
// passes the monotone safeguard (safeguard.h) before it is applied: in
// sequential order each player's move alone, in simultaneous order the moves
// of the step together.
#pragma once

#include "gig/concept.h"
#include "gig/plugin.h"
#include "nash/safeguard.h"

namespace gig::concepts {

class Nash : public DynamicsConcept {
 public:
  Nash(bool sequential, double tolerance, int max_steps, SafeguardOptions safeguard = {},
       std::shared_ptr<const Game> game = nullptr)
      : sequential_(sequential),
        tolerance_(tolerance),
        max_steps_(max_steps),
        safeguard_(safeguard),
        game_(std::move(game)) {}
  RunOutcome Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                 const EventSchedule& events, RunObserver& observer) override;
  int StepLimit() const override { return max_steps_; }
  static Schema ParamSchema();

 private:
  bool sequential_;
  double tolerance_;
  int max_steps_;
  SafeguardOptions safeguard_;
  std::shared_ptr<const Game> game_;  // for the safeguard's values
};

}  // namespace gig::concepts
