// The value of the point the subspace solver returns, made a certified lower
// bound where the program's form allows it. The stopping test leaves y
// violating the large blocks by at most ε. When the program maximises a
// single variable t that enters every LMI block as −s·I (s ≥ 0), no cone and
// no equality, and every inequality only with a coefficient ≥ 0 (an
// eigenvalue program: the operator's α), then lowering t by the largest
// violation over s makes every block hold at the point returned, without
// breaking anything else: cᵀy is then the exact value of a feasible point
// (docs/model.md §2b).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "gig/convex_program.h"

namespace gig::sdp {

// The variable t and, per LMI block, s (the block's coefficient of t is −s·I);
// none when the program is not of that form.
struct EigenvalueForm {
  int variable = -1;
  std::vector<double> shift_per_unit;  // s per LMI block
};
std::optional<EigenvalueForm> FindEigenvalueForm(const ConvexProgram& program);

// How far t must come down so that every block with a violation `deficit[b]`
// (−λ_min of the block at y, when positive) holds: max over blocks of
// deficit/s; +∞ when a violated block has s = 0.
double DescentForFeasibility(const EigenvalueForm& form, const std::vector<double>& deficit);

}  // namespace gig::sdp
