// The manifest of the Ipopt solver plugin library (libgig-ipopt.so): one
// solver, "ipopt", for nonlinear programs. Example:
//   solver: {plugin: ipopt, tol: 1e-10, hessian: limited-memory}
#include <memory>

#include "gig/plugin.h"
#include "ipopt_solver.h"

namespace {

gig::Schema IpoptSchema() {
  const gig::IpoptOptions d;
  gig::Schema s;
  s.Double("tol", "Ipopt's tol: the optimum's scaled first-order error")
      .Default(d.tol).Min(0.0, /*exclusive=*/true);
  s.Double("acceptable_tol", "Ipopt's acceptable_tol: stopping there is reported reduced-accuracy")
      .Default(d.acceptable_tol).Min(0.0, /*exclusive=*/true);
  s.Double("constr_viol_tol", "Ipopt's constr_viol_tol: absolute constraint violation allowed")
      .Default(d.constr_viol_tol).Min(0.0, /*exclusive=*/true);
  s.Int("max_iter", "Ipopt's max_iter: iteration limit").Default(d.max_iter).Min(0);
  s.Enum("hessian", {"auto", "exact", "limited-memory"},
         "Hessian of the Lagrangian: exact when every function gives one (auto), or L-BFGS")
      .Default(d.hessian);
  s.Double("feasibility_check",
           "a point Ipopt calls solved but that violates a constraint by more is a failure")
      .Default(d.feasibility_check).Min(0.0, /*exclusive=*/true);
  return s;
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-ipopt";
  gig::PluginSpec spec;
  spec.name = "ipopt";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "Ipopt 3.11 interior-point solver for nonlinear programs (MUMPS)";
  spec.schema = IpoptSchema();
  spec.family = "nonlinear";
  spec.family_default = true;
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::Params& p = ctx.params;
    gig::IpoptOptions o;
    o.tol = p.GetDouble("tol");
    o.acceptable_tol = p.GetDouble("acceptable_tol");
    o.constr_viol_tol = p.GetDouble("constr_viol_tol");
    o.max_iter = p.GetInt("max_iter");
    o.hessian = p.GetString("hessian");
    o.feasibility_check = p.GetDouble("feasibility_check");
    return std::make_unique<gig::IpoptSolver>(o);
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
