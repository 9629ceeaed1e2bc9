// The SDPA plugin's engine (libgig-sdpa-engine.so, gig/deferred_solver.h):
// SdpaSolver with SDPA, MUMPS, BLAS and LAPACK, opened at the first solve, so
// that the plugin (libgig-sdpa.so: schema, option checks) loads none of them.
#pragma once

#include "sdpa_solver.h"

namespace gig {

inline constexpr const char* kSdpaEngineFile = "libgig-sdpa-engine.so";
inline constexpr const char* kSdpaEngineEntry = "gig_sdpa_engine_make";
// The entry's type: a new SdpaSolver with checked `options`.
using SdpaEngineMake = ConicSolver* (*)(const SdpaOptions& options);

}  // namespace gig
