// The config a command runs: FILE (the positional "config" option) or the
// embedded case 1, with --unset removals applied first, then --set overrides.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "gig/config.h"

namespace gig::app {

Document LoadConfigArgument(const boost::program_options::variables_map& vm,
                            const std::vector<std::string>& unsets,
                            const std::vector<std::string>& overrides);

}  // namespace gig::app
