#include "command_failure.h"

#include <exception>
#include <iostream>

#include "commands.h"
#include "gig/error.h"
#include "gig/output_folder.h"

namespace gig::app {

int ExitForCurrentException(const std::string& command) {
  try {
    throw;
  } catch (const ConfigError& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PluginError& e) {
    std::cerr << command << ": plugin error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return kExitError;
  } catch (...) {
    std::cerr << command << ": error: an unknown exception\n";
    return kExitError;
  }
}

}  // namespace gig::app
