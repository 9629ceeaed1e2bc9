// Polishing an interior-point LP solution. An interior-point solver stops
// near the relative interior of the optimal face, a relative 1e-7 or so from
// the optimum (its gap tolerance). A linear objective is constant on the
// affine hull of the optimal face, so projecting the solution onto the
// affine set where the constraints nearly tight at it hold with equality
// lands, when that set is the face's hull, on an exactly optimal point.
// Several activity thresholds are tried; a candidate is kept only when it is
// feasible (to 1e-12 of each row's size), so whatever is returned is a
// feasible point, never better than the true optimum.
#pragma once

#include <Eigen/Dense>
#include <optional>

#include "gig/convex_program.h"

namespace gig::finite {

// The best feasible projection of y (by cᵀy) over thresholds 1e-9 … 1e-4,
// or nullopt when none is feasible or none beats y itself (y may be
// slightly infeasible; then any feasible candidate is preferred). Linear
// constraints only: LMIs and cones are ignored, so call it for LPs.
std::optional<Eigen::VectorXd> PolishLpSolution(const ConvexProgram& program,
                                                const Eigen::VectorXd& y);

}  // namespace gig::finite
