// SDPA's options (param.sdpa, PARAMETER_DEFAULT) and gig's acceptance rule
// for pdFEAS, bound once: schema, reader and checks come from this binding.
#include "sdpa_solver.h"

namespace gig {

const OptionBinding<SdpaOptions>& SdpaOptionBinding() {
  using O = SdpaOptions;
  static const OptionBinding<O> binding =
      OptionBinding<O>("sdpa")
          .Int("maxIteration", &O::maxIteration, "maximum number of interior-point iterations",
               Range::AtLeast(1))
          .Double("epsilonStar", &O::epsilonStar, "relative duality gap tolerance (SDPA's pdOPT)",
                  Range::Positive())
          .Double("epsilonDash", &O::epsilonDash, "relative primal and dual feasibility tolerance",
                  Range::Positive())
          .Double("lambdaStar", &O::lambdaStar, "scale of the initial point (X = Y = lambdaStar·I)",
                  Range::Positive())
          .Double("omegaStar", &O::omegaStar,
                  "how far the infeasibility may grow before infeasibility is declared", Range::Above(1.0))
          .Double("lowerBound", &O::lowerBound,
                  "SDPA's primal objective below this: unbounded (gig's maximum above −lowerBound)")
          .Double("upperBound", &O::upperBound,
                  "SDPA's dual objective above this: its primal (gig's program) infeasible")
          .Double("betaStar", &O::betaStar, "centring parameter for feasible iterates",
                  Range::Between(0.0, 1.0, false, true))
          .Double("betaBar", &O::betaBar, "centring parameter for infeasible iterates",
                  Range::Between(0.0, 1.0, false, true))
          .Double("gammaStar", &O::gammaStar, "fraction of the step to the cone boundary taken",
                  Range::Between(0.0, 1.0, true, true))
          .Double("accept_gap", &O::accept_gap,
                  "SDPA's pdFEAS is accepted as optimal when the relative duality gap is at most this",
                  Range::NonNegative())
          .Require("lowerBound", [](const O& o) { return o.lowerBound < o.upperBound; },
                   "must be below upperBound")
          .Require("betaStar", [](const O& o) { return o.betaStar <= o.betaBar; },
                   "must not exceed betaBar");
  return binding;
}

}  // namespace gig
