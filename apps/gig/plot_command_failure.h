// The exit status and message of `gig plot` or `gig report` failing with an
// exception: call inside a catch (...) block. A bad run or sweep file, figure
// name, selection, an empty sweep or a bad -o is bad input (exit 2); a
// drawing failure or anything else is exit 1.
#pragma once

#include <string>

namespace gig::app {

int ExitForCurrentPlotException(const std::string& command);

}  // namespace gig::app
