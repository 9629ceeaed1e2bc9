// The working memory a player's programs need in the solver that solves
// them: the player describes its programs' shapes, the solver plans its own
// workspace for them, and the engine adds the plans up with every plugin's
// own estimate (gig/memory_estimate.h).
#pragma once

#include "gig/memory_estimate.h"
#include "gig/player.h"
#include "gig/solver.h"

namespace gig {

// What `solver` will hold while it solves `player`'s largest program (empty:
// the player or the solver describes nothing).
GIG_API MemoryPlan ProgramWorkingMemory(const Player& player, const Solver& solver);

}  // namespace gig
