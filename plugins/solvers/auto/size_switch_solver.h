// gig::SizeSwitchSolver: the solver plugin "auto". It holds two solvers,
// created through the registry from its `small` and `large` sections
// (CSDP and SDPA by default), and hands each program to one of them by size:
// `large` when the program's largest matrix block (an LMI's side, or m + 1
// for a cone on m entries, as the block form builds it) is at least
// `threshold`, `small` otherwise. The threshold comes from bench/bench_solvers
// (docs/performance.md).
#pragma once

#include <memory>
#include <string>

#include "gig/solver.h"

namespace gig {

// The largest matrix block the block form of `program` has (0 if none).
int LargestMatrixBlock(const ConvexProgram& program);

class SizeSwitchSolver : public ConicSolver {
 public:
  SizeSwitchSolver(std::shared_ptr<ConicSolver> small, std::string small_name,
                   std::shared_ptr<ConicSolver> large, std::string large_name, int threshold);

  // Safe from several threads when both solvers are (the Solver contract).
  SolveResult Solve(const ConvexProgram& program) override;

 private:
  std::shared_ptr<ConicSolver> small_;
  std::string small_name_;
  std::shared_ptr<ConicSolver> large_;
  std::string large_name_;
  int threshold_;
};

}  // namespace gig
