// What the subspace solver holds while it solves a program of a given shape
// (gig/program_memory.h), as SolveByRounds allocates it (subspace_solver.cpp):
//   - per large block a basis of n × k doubles, and the remembered one kept
//     from one solve to the next (basis_memory.h);
//   - then, one after the other: the restricted program with what the inner
//     solver holds for it, or an eigenvalue check (BlockAt's dense n×n copy
//     of one block, dsyevr's workspace and the q vectors it returns).
// The inner solver on the whole program (a fallback when the rounds do not
// converge) is not planned: planned, it would make every estimate that of
// the inner solver alone.
#include <algorithm>
#include <cmath>

#include "block_form_memory.h"
#include "subspace_solver.h"

namespace gig {

namespace {

// A basis is planned with the start (initial_vectors) and this many rounds
// of added vectors: 28 columns by default, against the 17–27 the bases of
// the 600- to 2,000-robot operators end with (docs/performance.md). The
// restricted program's coefficients, dense k×k for every variable, grow
// with its square.
constexpr double kPlannedRounds = 2.0;
// dsyevr's workspace per row: 26 doubles and 10 ints (LAPACK's minimum).
constexpr double kCheckBytesPerRow = 8.0 * 26.0 + 4.0 * 10.0;

}  // namespace

MemoryPlan SubspaceSolver::WorkingMemory(const ProgramShape& shape) const {
  ProgramShape restricted = shape;
  double basis_bytes = 0.0, remembered_bytes = 0.0, check_bytes = 0.0, largest = 0.0;
  double large_blocks = 0.0;
  for (LmiShape& lmi : restricted.lmis) {
    if (lmi.count <= 0.0 || lmi.side < options_.min_block) continue;
    const double n = lmi.side;
    const double k =
        std::min(std::floor(options_.max_fraction * n),
                 options_.initial_vectors + kPlannedRounds * options_.added_vectors);
    basis_bytes += lmi.count * 8.0 * n * (k + options_.added_vectors);
    if (options_.remember)
      remembered_bytes += lmi.count * 8.0 * n * std::min<double>(k, options_.remembered_vectors);
    check_bytes = std::max(check_bytes, 8.0 * n * n + kCheckBytesPerRow * n +
                                            8.0 * n * options_.added_vectors);
    largest = std::max(largest, n);
    large_blocks += lmi.count;
    // PᵀFᵢP is dense k×k for every variable that enters the block.
    lmi.nonzeros = std::min(shape.variables, lmi.nonzeros) * k * k;
    lmi.side = k;
  }
  if (large_blocks == 0.0) {
    MemoryPlan plan = SolverWorkingMemory(*inner_, shape);
    for (MemoryItem& item : plan) item.what += " (subspace: no block to restrict)";
    return plan;
  }
  const MemoryPlan inner = SolverWorkingMemory(*inner_, restricted);
  double inner_transient = 0.0;
  MemoryPlan plan;
  for (const MemoryItem& item : inner)
    if (item.transient)
      inner_transient = std::max(inner_transient, item.bytes);
    else
      plan.push_back(item);  // what the inner solver keeps
  const double rounds = ProgramBytes(restricted) + inner_transient;
  const std::string blocks = sdp::CountText(large_blocks) + (large_blocks == 1.0 ? " block" : " blocks");
  plan.push_back({basis_bytes + std::max(rounds, check_bytes),
                  "for the subspace solver's bases of " + blocks + " of side up to " +
                      sdp::CountText(largest) + ", its eigenvalue checks and the restricted "
                      "programs in " + inner_name_,
                  /*transient=*/true});
  if (remembered_bytes > 0.0)
    plan.push_back({remembered_bytes, "for the subspace solver's remembered bases"});
  return plan;
}

}  // namespace gig
