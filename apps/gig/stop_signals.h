// SIGINT and SIGTERM as a stop request (gig run, sweep, designs, explore,
// verify): the first sets the process's flag (gig::ProcessStopFlag), and the
// work stops within the search or solve under way; a second one ends the
// process at once. Commands that have nothing to keep (plot, report) end at
// once instead, after removing what they had staged.
#pragma once

#include "gig/stopping.h"

namespace gig::app {

// The flag the handlers set (0: no signal yet).
StopFlag& StopRequest();
void CatchStopSignals();
// A command that ends at the first signal, after `cleanup` (run on a normal
// thread, not in a signal handler; it must not throw).
using StopCleanup = void (*)();
void EndOnStopSignals(StopCleanup cleanup);
const char* SignalName(int signal);

}  // namespace gig::app
