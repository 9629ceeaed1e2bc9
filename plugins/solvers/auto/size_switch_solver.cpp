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

SizeSwitchSolver::SizeSwitchSolver(std::vector<Tier> tiers) : tiers_(std::move(tiers)) {}

const SizeSwitchSolver::Tier& SizeSwitchSolver::TierFor(double size) const {
  size_t tier = 0;
  while (tier + 1 < tiers_.size() && size >= tiers_[tier + 1].from) ++tier;
  return tiers_[tier];
}

MemoryPlan SizeSwitchSolver::WorkingMemory(const ProgramShape& shape) const {
  const Tier& chosen = TierFor(shape.LargestMatrixBlock());
  MemoryPlan plan = SolverWorkingMemory(*chosen.solver, shape);
  for (MemoryItem& item : plan) item.what += " (auto: " + chosen.name + ")";
  return plan;
}

SolveResult SizeSwitchSolver::Solve(const ConvexProgram& program) {
  const int size = LargestMatrixBlock(program);
  size_t tier = 0;
  while (tier + 1 < tiers_.size() && size >= tiers_[tier + 1].from) ++tier;
  SolveResult r = tiers_[tier].solver->Solve(program);
  std::string rule;
  if (tier > 0) rule += " >= " + std::to_string(tiers_[tier].from);
  if (tier + 1 < tiers_.size()) rule += std::string(tier > 0 ? "," : "") + " < " + std::to_string(tiers_[tier + 1].from);
  r.solver_message = "auto: " + tiers_[tier].name + " (largest block " + std::to_string(size) + rule +
                     "): " + r.solver_message;
  return r;
}

}  // namespace gig
