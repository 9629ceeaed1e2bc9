// The subspace plugin's engine (libgig-subspace-engine.so,
// gig/deferred_solver.h): SubspaceSolver with LAPACK and OpenBLAS, opened at
// the first solve, so that the plugin (libgig-subspace.so: schema, options,
// its inner solver) loads none of them.
#pragma once

#include <memory>
#include <string>

#include "subspace_solver.h"

namespace gig {

inline constexpr const char* kSubspaceEngineFile = "libgig-subspace-engine.so";
inline constexpr const char* kSubspaceEngineEntry = "gig_subspace_engine_make";
// The entry's type: a new SubspaceSolver over `inner` (named `inner_name`).
using SubspaceEngineMake = ConicSolver* (*)(std::shared_ptr<ConicSolver> inner, const std::string& inner_name,
                                            const SubspaceOptions& options);

}  // namespace gig
