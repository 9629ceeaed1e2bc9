// The exit status and message of a command that failed with an exception:
// call inside a catch (...) block. ConfigError, OutputError and PluginError
// are bad input (exit 2); anything else is exit 1.
#pragma once

#include <string>

namespace gig::app {

int ExitForCurrentException(const std::string& command);

}  // namespace gig::app
