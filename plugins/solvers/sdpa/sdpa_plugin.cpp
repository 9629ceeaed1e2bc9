// The manifest of the SDPA solver plugin library (libgig-sdpa.so): one solver,
// "sdpa", whose parameters are SDPA's own (param.sdpa, with the defaults of
// SDPA's PARAMETER_DEFAULT set) plus gig's acceptance rule for SDPA's pdFEAS.
// Example:  solver: {plugin: sdpa, epsilonStar: 1e-8}
// SDPA itself is in the engine (sdpa_engine.h), opened at the first solve.
#include <memory>

#include "gig/deferred_solver.h"
#include "gig/error.h"
#include "gig/plugin.h"
#include "sdpa_engine.h"

namespace {

std::shared_ptr<gig::ConicSolver> MakeSdpaSolver(const gig::SdpaOptions& options) {
  const gig::EngineEntry engine = gig::OpenEngineEntry(reinterpret_cast<const void*>(&MakeSdpaSolver),
                                                       gig::kSdpaEngineFile, gig::kSdpaEngineEntry);
  return gig::HoldingEngine(reinterpret_cast<gig::SdpaEngineMake>(engine.function)(options), engine.library);
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-sdpa";

  gig::PluginSpec spec;
  spec.name = "sdpa";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "SDPA 7.3 primal-dual interior-point SDP solver";
  spec.schema = gig::SdpaOptionBinding().MakeSchema();
  spec.family = "conic";
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    // The options are read and checked now (errors at their keys); the
    // solver is made at its first use.
    const gig::SdpaOptions options = gig::SdpaOptionBinding().Read(ctx.params);
    return std::make_unique<gig::DeferredConicSolver>([options] { return MakeSdpaSolver(options); });
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
