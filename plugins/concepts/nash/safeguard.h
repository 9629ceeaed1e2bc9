// The monotone step safeguard of the Nash dynamics: a step is accepted only
// if the true robust value does not decrease for any player who moved in it.
//
// The true robust value of a state for a player is the game's value after
// the exact best response of the follower it anticipates (for the MAS game:
// λ₂ from exact weights under the exact worst jamming attack), or the game's
// value itself when it anticipates nothing. A rejected step is shrunk,
// halving it up to `max_halvings` times (gig::ScalableMove); if no length keeps
// the value, the movers stay. This makes true the monotonicity the paper's
// convergence argument assumes of the linearised best responses.
#pragma once

#include <vector>

#include "gig/follower.h"
#include "gig/concept.h"
#include "gig/game.h"

namespace gig::concepts {

struct SafeguardOptions {
  bool enabled = false;
  int max_halvings = 4;
};

double RobustValue(const Game& game, const Follower* follower, const State& state);

// Guards the moves of `records` (taken together from `state`; one record in
// sequential order), `followers[i]` being what record i's player anticipates.
// Records that were skipped or whose move is empty are left alone. Each
// guarded record's move is replaced by the accepted one (scaled, or a stay:
// Scaled(0), null for a move that is no ScalableMove)
// and its `safeguard` is set to {robust_before, full_step_after,
// robust_after, halvings, factor, outcome: accepted | shrunk | rejected}.
void GuardMoves(const Game& game, const std::vector<MoveRecord*>& records,
                const std::vector<const Follower*>& followers, const State& state,
                int max_halvings);

}  // namespace gig::concepts
