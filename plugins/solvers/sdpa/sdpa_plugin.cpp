// The manifest of the SDPA solver plugin library (libgig-sdpa.so): one solver,
// "sdpa", whose parameters are SDPA's own (param.sdpa, with the defaults of
// SDPA's PARAMETER_DEFAULT set) plus gig's acceptance rule for SDPA's pdFEAS.
// Example:  solver: {plugin: sdpa, epsilonStar: 1e-8}
#include <memory>

#include "gig/error.h"
#include "gig/plugin.h"
#include "sdpa_solver.h"

namespace {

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
    return std::make_unique<gig::SdpaSolver>(gig::SdpaOptionBinding().Read(ctx.params));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
