// Ipopt's options as gig exposes them, bound once: schema, reader and checks
// come from this binding.
#include "ipopt_solver.h"

namespace gig {

const OptionBinding<IpoptOptions>& IpoptOptionBinding() {
  using O = IpoptOptions;
  static const OptionBinding<O> binding =
      OptionBinding<O>("ipopt")
          .Double("tol", &O::tol, "Ipopt's tol: the optimum's scaled first-order error", Range::Positive())
          .Double("acceptable_tol", &O::acceptable_tol,
                  "Ipopt's acceptable_tol: stopping there is reported reduced-accuracy", Range::Positive())
          .Double("constr_viol_tol", &O::constr_viol_tol,
                  "Ipopt's constr_viol_tol: absolute constraint violation allowed", Range::Positive())
          .Int("max_iter", &O::max_iter, "Ipopt's max_iter: iteration limit", Range::AtLeast(0))
          .Enum("hessian", &O::hessian, {"auto", "exact", "limited-memory"},
                "Hessian of the Lagrangian: exact when every function gives one (auto), or L-BFGS")
          .Double("feasibility_check", &O::feasibility_check,
                  "a point Ipopt calls solved but that violates a constraint by more is a failure",
                  Range::Positive());
  return binding;
}

}  // namespace gig
