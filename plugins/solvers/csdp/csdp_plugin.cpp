// The manifest of the CSDP solver plugin library (libgig-gig_csdp.so): one
// solver, "csdp", whose parameters are CSDP's own (struct paramstruc, with
// CSDP's defaults). Example:  solver: {plugin: csdp, maxiter: 200, objtol: 1e-9}
#include <memory>

#include "csdp_solver.h"
#include "gig/error.h"
#include "gig/plugin.h"

namespace {

gig::Schema CsdpSchema() {
  const gig::CsdpOptions d;
  gig::Schema s;
  s.Double("axtol", "relative primal infeasibility tolerance (CSDP's primal, ‖A(X) − a‖)")
      .Default(d.axtol).Min(0.0, /*exclusive=*/true);
  s.Double("atytol", "relative dual infeasibility tolerance (our LMIs, ‖A'(y) − C − Z‖)")
      .Default(d.atytol).Min(0.0, /*exclusive=*/true);
  s.Double("objtol", "relative duality gap tolerance")
      .Default(d.objtol).Min(0.0, /*exclusive=*/true);
  s.Double("pinftol", "certificate threshold to declare CSDP's primal infeasible (ours unbounded)")
      .Default(d.pinftol).Min(0.0, /*exclusive=*/true);
  s.Double("dinftol", "certificate threshold to declare CSDP's dual infeasible (ours infeasible)")
      .Default(d.dinftol).Min(0.0, /*exclusive=*/true);
  s.Int("maxiter", "maximum number of interior-point iterations")
      .Default(d.maxiter).Min(1);
  s.Double("minstepfrac", "smallest fraction of the step to the cone boundary taken")
      .Default(d.minstepfrac).Min(0.0, /*exclusive=*/true).Max(1.0);
  s.Double("maxstepfrac", "largest fraction of the step to the cone boundary taken")
      .Default(d.maxstepfrac).Min(0.0, /*exclusive=*/true).Max(1.0);
  s.Double("minstepp", "primal step length below which the line search counts as failed")
      .Default(d.minstepp).Min(0.0, /*exclusive=*/true);
  s.Double("minstepd", "dual step length below which the line search counts as failed")
      .Default(d.minstepd).Min(0.0, /*exclusive=*/true);
  s.Int("usexzgap", "1: duality gap measured as tr(XZ); 0: as dual − primal objective")
      .Default(d.usexzgap).Min(0).Max(1);
  s.Int("tweakgap", "1 (with usexzgap 0): correct a negative duality gap at the end")
      .Default(d.tweakgap).Min(0).Max(1);
  s.Int("affine", "1: primal-dual affine steps only, no centring")
      .Default(d.affine).Min(0).Max(1);
  s.Double("perturbobj", "> 0: perturb the objective slightly for stability; 0: do not")
      .Default(d.perturbobj).Min(0.0);
  s.Int("fastmode", "1: faster and less accurate (no iterative refinement)")
      .Default(d.fastmode).Min(0).Max(1);
  return s;
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-csdp";

  gig::PluginSpec spec;
  spec.name = "csdp";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "CSDP 6.2 interior-point SDP solver (the conic default)";
  spec.schema = CsdpSchema();
  spec.family = "conic";
  spec.family_default = true;
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::Params& p = ctx.params;
    gig::CsdpOptions o;
    o.axtol = p.GetDouble("axtol");
    o.atytol = p.GetDouble("atytol");
    o.objtol = p.GetDouble("objtol");
    o.pinftol = p.GetDouble("pinftol");
    o.dinftol = p.GetDouble("dinftol");
    o.maxiter = p.GetInt("maxiter");
    o.minstepfrac = p.GetDouble("minstepfrac");
    o.maxstepfrac = p.GetDouble("maxstepfrac");
    if (o.maxstepfrac >= 1.0) throw p.Error("maxstepfrac", "must be below 1");
    if (o.minstepfrac > o.maxstepfrac)
      throw p.Error("minstepfrac", "must not exceed maxstepfrac");
    o.minstepp = p.GetDouble("minstepp");
    o.minstepd = p.GetDouble("minstepd");
    o.usexzgap = p.GetInt("usexzgap");
    o.tweakgap = p.GetInt("tweakgap");
    o.affine = p.GetInt("affine");
    o.perturbobj = p.GetDouble("perturbobj");
    o.fastmode = p.GetInt("fastmode");
    return std::make_unique<gig::CsdpSolver>(o);
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
