// gig::SizeSwitchSolver: the solver plugin "auto". It holds three solvers,
// created through the registry from its `small`, `large` and `huge` sections
// (CSDP, SDPA and the subspace solver by default), and hands each program to
// one of them by the size of its largest matrix block (an LMI's side, or
// m + 1 for a cone on m entries, as the block form builds it): `huge` from
// `subspace_from` on, `large` from `threshold` on, `small` below. The
// thresholds are measured (bench/bench_solvers, bench/bench_scale;
// docs/performance.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/program_memory.h"
#include "gig/solver.h"

namespace gig {

// The largest matrix block the block form of `program` has (0 if none).
int LargestMatrixBlock(const ConvexProgram& program);

class SizeSwitchSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  struct Tier {
    std::shared_ptr<ConicSolver> solver;
    std::string name;
    int from = 0;  // the smallest largest-block side this tier solves
  };
  // Tiers in increasing `from`; the first has from 0.
  explicit SizeSwitchSolver(std::vector<Tier> tiers);

  // Safe from several threads when both solvers are (the Solver contract).
  SolveResult Solve(const ConvexProgram& program) override;
  // What the tier that would solve a program of `shape` plans for it.
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override;

 private:
  // The tier for a largest matrix block of side `size`.
  const Tier& TierFor(double size) const;
  std::vector<Tier> tiers_;
};

}  // namespace gig
