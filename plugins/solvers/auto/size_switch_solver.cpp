#include "size_switch_solver.h"

#include <algorithm>
#include <utility>

namespace gig {

int LargestMatrixBlock(const ConvexProgram& program) {
  int largest = 0;
  for (const auto& lmi : program.lmis())
    if (lmi.constant.rows() >= 2) largest = std::max(largest, static_cast<int>(lmi.constant.rows()));
  for (const auto& cone : program.cones())
    if (cone.a.rows() > 0) largest = std::max(largest, static_cast<int>(cone.a.rows()) + 1);
  return largest;
}

SizeSwitchSolver::SizeSwitchSolver(std::shared_ptr<ConicSolver> small, std::string small_name,
                                   std::shared_ptr<ConicSolver> large, std::string large_name,
                                   int threshold)
    : small_(std::move(small)),
      small_name_(std::move(small_name)),
      large_(std::move(large)),
      large_name_(std::move(large_name)),
      threshold_(threshold) {}

SolveResult SizeSwitchSolver::Solve(const ConvexProgram& program) {
  const int size = LargestMatrixBlock(program);
  const bool large = size >= threshold_;
  SolveResult r = (large ? large_ : small_)->Solve(program);
  r.solver_message = "auto: " + (large ? large_name_ : small_name_) + " (largest block " +
                     std::to_string(size) + (large ? " >= " : " < ") + "threshold " +
                     std::to_string(threshold_) + "): " + r.solver_message;
  return r;
}

}  // namespace gig
