// SIGINT and SIGTERM as a stop request (gig run, gig sweep): the first sets
// the flag, and the work stops after the solve under way; a second one ends
// the process at once.
#pragma once

#include "gig/stopping.h"

namespace gig::app {

// The flag the handlers set (0: no signal yet).
StopFlag& StopRequest();
void CatchStopSignals();
const char* SignalName(int signal);

}  // namespace gig::app
