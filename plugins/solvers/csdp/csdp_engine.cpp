// The one function of libgig-csdp-engine.so (csdp_engine.h).
#include "csdp_engine.h"

extern "C" __attribute__((visibility("default"))) gig::ConicSolver* gig_csdp_engine_make(
    const gig::CsdpOptions& options) {
  return new gig::CsdpSolver(options);
}
