// SIGINT and SIGTERM for the commands that run games: the first one sets a
// stop flag (the run stops after the solve under way and writes what it
// recorded); a second one ends the process at once.
#pragma once

#include "gig/stopping.h"

namespace gig::app {

// The flag the first signal sets (0 until then).
const StopFlag& StopSignalFlag();
// Installs the handlers; call once, before the run.
void CatchStopSignals();
const char* SignalName(int signal);

}  // namespace gig::app
