// CSDP's options (struct paramstruc), bound once: the plugin's schema and
// reader and the solver's checks all come from this binding.
#include "csdp_solver.h"

namespace gig {

const OptionBinding<CsdpOptions>& CsdpOptionBinding() {
  using O = CsdpOptions;
  static const OptionBinding<O> binding =
      OptionBinding<O>("csdp")
          .Double("axtol", &O::axtol, "relative primal infeasibility tolerance (CSDP's primal, ‖A(X) − a‖)",
                  Range::Positive())
          .Double("atytol", &O::atytol, "relative dual infeasibility tolerance (our LMIs, ‖A'(y) − C − Z‖)",
                  Range::Positive())
          .Double("objtol", &O::objtol, "relative duality gap tolerance", Range::Positive())
          .Double("pinftol", &O::pinftol,
                  "certificate threshold to declare CSDP's primal infeasible (ours unbounded)",
                  Range::Positive())
          .Double("dinftol", &O::dinftol,
                  "certificate threshold to declare CSDP's dual infeasible (ours infeasible)",
                  Range::Positive())
          .Int("maxiter", &O::maxiter, "maximum number of interior-point iterations", Range::AtLeast(1))
          .Double("minstepfrac", &O::minstepfrac,
                  "smallest fraction of the step to the cone boundary taken",
                  Range::Between(0.0, 1.0, true, true))
          .Double("maxstepfrac", &O::maxstepfrac,
                  "largest fraction of the step to the cone boundary taken",
                  Range::Between(0.0, 1.0, true, true))
          .Double("minstepp", &O::minstepp,
                  "primal step length below which the line search counts as failed", Range::Positive())
          .Double("minstepd", &O::minstepd,
                  "dual step length below which the line search counts as failed", Range::Positive())
          .Int("usexzgap", &O::usexzgap, "1: duality gap measured as tr(XZ); 0: as dual − primal objective",
               Range::Flag())
          .Int("tweakgap", &O::tweakgap, "1 (with usexzgap 0): correct a negative duality gap at the end",
               Range::Flag())
          .Int("affine", &O::affine, "1: primal-dual affine steps only, no centring", Range::Flag())
          .Double("perturbobj", &O::perturbobj, "> 0: perturb the objective slightly for stability; 0: do not",
                  Range::NonNegative())
          .Int("fastmode", &O::fastmode, "1: faster and less accurate (no iterative refinement)",
               Range::Flag())
          .Require("minstepfrac", [](const O& o) { return o.minstepfrac <= o.maxstepfrac; },
                   "must not exceed maxstepfrac");
  return binding;
}

}  // namespace gig
