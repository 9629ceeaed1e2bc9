// The one function of libgig-subspace-engine.so (subspace_engine.h).
#include "subspace_engine.h"

#include <utility>

extern "C" __attribute__((visibility("default"))) gig::ConicSolver* gig_subspace_engine_make(
    std::shared_ptr<gig::ConicSolver> inner, const std::string& inner_name,
    const gig::SubspaceOptions& options) {
  return new gig::SubspaceSolver(std::move(inner), inner_name, options);
}
