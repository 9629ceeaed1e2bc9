// The manifest of the CSDP solver plugin library (libgig-gig_csdp.so): one
// solver, "csdp", whose parameters are CSDP's own (struct paramstruc, with
// CSDP's defaults). Example:  solver: {plugin: csdp, maxiter: 200, objtol: 1e-9}
#include <memory>

#include "csdp_solver.h"
#include "gig/error.h"
#include "gig/plugin.h"

namespace {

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
    return std::make_unique<gig::CsdpSolver>(gig::CsdpOptionBinding().Read(ctx.params));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
