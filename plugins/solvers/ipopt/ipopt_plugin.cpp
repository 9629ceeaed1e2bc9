// The manifest of the Ipopt solver plugin library (libgig-ipopt.so): one
// solver, "ipopt", for nonlinear programs. Example:
//   solver: {plugin: ipopt, tol: 1e-10, hessian: limited-memory}
#include <memory>

#include "gig/plugin.h"
#include "ipopt_solver.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-ipopt";
  gig::PluginSpec spec;
  spec.name = "ipopt";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "Ipopt 3.11 interior-point solver for nonlinear programs (MUMPS)";
  spec.schema = gig::IpoptOptionBinding().MakeSchema();
  spec.family = "nonlinear";
  spec.family_default = true;
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    return std::make_unique<gig::IpoptSolver>(gig::IpoptOptionBinding().Read(ctx.params));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
