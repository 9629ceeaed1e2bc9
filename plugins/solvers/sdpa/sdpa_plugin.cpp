// The manifest of the SDPA solver plugin library (libgig-sdpa.so): one solver,
// "sdpa", whose parameters are SDPA's own (param.sdpa, with the defaults of
// SDPA's PARAMETER_DEFAULT set) plus gig's acceptance rule for SDPA's pdFEAS.
// Example:  solver: {plugin: sdpa, epsilonStar: 1e-8}
#include <memory>

#include "gig/error.h"
#include "gig/plugin.h"
#include "sdpa_solver.h"

namespace {

gig::Schema SdpaSchema() {
  const gig::SdpaOptions d;
  gig::Schema s;
  s.Int("maxIteration", "maximum number of interior-point iterations")
      .Default(d.maxIteration).Min(1);
  s.Double("epsilonStar", "relative duality gap tolerance (SDPA's pdOPT)")
      .Default(d.epsilonStar).Min(0.0, /*exclusive=*/true);
  s.Double("epsilonDash", "relative primal and dual feasibility tolerance")
      .Default(d.epsilonDash).Min(0.0, /*exclusive=*/true);
  s.Double("lambdaStar", "scale of the initial point (X = Y = lambdaStar·I)")
      .Default(d.lambdaStar).Min(0.0, /*exclusive=*/true);
  s.Double("omegaStar", "how far the infeasibility may grow before infeasibility is declared")
      .Default(d.omegaStar).Min(1.0, /*exclusive=*/true);
  s.Double("lowerBound", "SDPA's primal objective below this: unbounded (gig's maximum above −lowerBound)")
      .Default(d.lowerBound);
  s.Double("upperBound", "SDPA's dual objective above this: its primal (gig's program) infeasible")
      .Default(d.upperBound);
  s.Double("betaStar", "centring parameter for feasible iterates")
      .Default(d.betaStar).Min(0.0).Max(1.0);
  s.Double("betaBar", "centring parameter for infeasible iterates")
      .Default(d.betaBar).Min(0.0).Max(1.0);
  s.Double("gammaStar", "fraction of the step to the cone boundary taken")
      .Default(d.gammaStar).Min(0.0, /*exclusive=*/true).Max(1.0);
  s.Double("accept_gap", "SDPA's pdFEAS is accepted as optimal when the relative duality gap is at most this")
      .Default(d.accept_gap).Min(0.0);
  return s;
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-sdpa";

  gig::PluginSpec spec;
  spec.name = "sdpa";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "SDPA 7.3 primal-dual interior-point SDP solver";
  spec.schema = SdpaSchema();
  spec.family = "conic";
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::Params& p = ctx.params;
    gig::SdpaOptions o;
    o.maxIteration = p.GetInt("maxIteration");
    o.epsilonStar = p.GetDouble("epsilonStar");
    o.epsilonDash = p.GetDouble("epsilonDash");
    o.lambdaStar = p.GetDouble("lambdaStar");
    o.omegaStar = p.GetDouble("omegaStar");
    o.lowerBound = p.GetDouble("lowerBound");
    o.upperBound = p.GetDouble("upperBound");
    if (o.lowerBound >= o.upperBound) throw p.Error("lowerBound", "must be below upperBound");
    o.betaStar = p.GetDouble("betaStar");
    o.betaBar = p.GetDouble("betaBar");
    if (o.betaBar >= 1.0) throw p.Error("betaBar", "must be below 1");
    if (o.betaStar > o.betaBar) throw p.Error("betaStar", "must not exceed betaBar");
    o.gammaStar = p.GetDouble("gammaStar");
    if (o.gammaStar >= 1.0) throw p.Error("gammaStar", "must be below 1");
    o.accept_gap = p.GetDouble("accept_gap");
    return std::make_unique<gig::SdpaSolver>(o);
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
