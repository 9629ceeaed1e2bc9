// A solver plugin that holds other solvers (auto, subspace) makes each from a
// section of its own config, e.g. `inner: {plugin: sdpa}`, through the
// registry: one helper, so that every such plugin refuses the same way.
#pragma once

#include <memory>
#include <string>

#include "gig/plugin.h"
#include "gig/solver.h"

namespace gig {

// The conic solver that the section `key` of the plugin being created names.
// ConfigError at that key when it names `self` (a plugin inside itself) or a
// solver of another family; `what_to_name` ends that message ("name csdp or
// sdpa"). `*name` gets the plugin's name.
GIG_API std::shared_ptr<ConicSolver> CreateNestedConicSolver(const CreateContext& ctx,
                                                             const std::string& key,
                                                             const std::string& self,
                                                             const std::string& what_to_name,
                                                             std::string* name);

}  // namespace gig
