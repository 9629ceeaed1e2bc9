// The CSDP plugin's engine (libgig-csdp-engine.so, gig/deferred_solver.h):
// CsdpSolver with CSDP, OpenBLAS and LAPACK, opened at the first solve, so
// that the plugin (libgig-csdp.so: schema, option checks) loads none of them.
#pragma once

#include "csdp_solver.h"

namespace gig {

inline constexpr const char* kCsdpEngineFile = "libgig-csdp-engine.so";
inline constexpr const char* kCsdpEngineEntry = "gig_csdp_engine_make";
// The entry's type: a new CsdpSolver with checked `options`.
using CsdpEngineMake = ConicSolver* (*)(const CsdpOptions& options);

}  // namespace gig
