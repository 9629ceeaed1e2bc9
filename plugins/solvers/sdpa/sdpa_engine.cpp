// The one function of libgig-sdpa-engine.so (sdpa_engine.h).
#include "sdpa_engine.h"

extern "C" __attribute__((visibility("default"))) gig::ConicSolver* gig_sdpa_engine_make(
    const gig::SdpaOptions& options) {
  return new gig::SdpaSolver(options);
}
