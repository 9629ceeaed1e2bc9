// The manifest of the CSDP solver plugin library (libgig-gig_csdp.so): one
// solver, "csdp", whose parameters are CSDP's own (struct paramstruc, with
// CSDP's defaults). Example:  solver: {plugin: csdp, maxiter: 200, objtol: 1e-9}
// CSDP itself is in the engine (csdp_engine.h), opened at the first solve.
#include <memory>

#include "csdp_engine.h"
#include "gig/deferred_solver.h"
#include "gig/error.h"
#include "gig/plugin.h"

namespace {

std::shared_ptr<gig::ConicSolver> MakeCsdpSolver(const gig::CsdpOptions& options) {
  const gig::EngineEntry engine = gig::OpenEngineEntry(reinterpret_cast<const void*>(&MakeCsdpSolver),
                                                       gig::kCsdpEngineFile, gig::kCsdpEngineEntry);
  return gig::HoldingEngine(reinterpret_cast<gig::CsdpEngineMake>(engine.function)(options), engine.library);
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-csdp";

  gig::PluginSpec spec;
  spec.name = "csdp";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "CSDP 6.2 interior-point SDP solver";
  spec.schema = gig::CsdpOptionBinding().MakeSchema();
  spec.family = "conic";  // not its default: auto, which hands small programs to CSDP
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    // The options are read and checked now (errors at their keys); the
    // solver is made at its first use.
    const gig::CsdpOptions options = gig::CsdpOptionBinding().Read(ctx.params);
    return std::make_unique<gig::DeferredConicSolver>([options] { return MakeCsdpSolver(options); });
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
