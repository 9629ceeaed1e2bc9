#include "gig/program_memory.h"

namespace gig {

MemoryPlan ProgramWorkingMemory(const Player& /*player*/, const Solver& /*solver*/) { return {}; }

}  // namespace gig
