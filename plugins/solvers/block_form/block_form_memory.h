// What an interior-point SDP solver holds while it solves a described
// program (gig/program_memory.h), from the block form that program would
// take (block_form.h): its matrix blocks, its diagonal block and its
// variables. CSDP and SDPA keep every matrix block dense, several copies of
// each (the iterates X and Z, their steps, inverses, factors and work
// matrices), and a dense Schur complement over the variables; each plugin
// says how many copies (measured: docs/performance.md, "Memory estimate").
#pragma once

#include <string>
#include <vector>

#include "gig/memory_estimate.h"
#include "gig/program_memory.h"

namespace gig::sdp {

struct BlockFormShape {
  std::vector<LmiShape> matrices;  // LMIs of side 2 or more, and the cones' arrow blocks
  double diagonal = 0.0;  // entries of the diagonal block: LMIs of side 1, inequalities
  double variables = 0.0;  // after equalities are eliminated (an upper bound)
  double equalities = 0.0;
  double nonzeros = 0.0;  // coefficient entries in every block

  double DenseEntries() const;   // Σ count · side² over the matrix blocks
  double BlockCount() const;     // matrix blocks, the diagonal one included
  double LargestSide() const;
  // "2 blocks of 1000×1000 and 200 smaller", for messages.
  std::string Describe() const;
};

BlockFormShape BlockFormOf(const ProgramShape& shape);

// What the block form itself holds (ReduceToBlocks): each matrix block's
// dense constant and, per variable, a sparse coefficient (its entries, and
// its column index even when it is empty).
double BlockFormBytes(const BlockFormShape& form);

// What one interior-point solver holds beyond the block form, per unit of it.
struct InteriorPointCosts {
  double fixed_bytes = 0.0;      // whatever the size: the library's own set-up
  double dense_copies = 0.0;     // n×n doubles per matrix block of side n
  double largest_block_copies = 0.0;  // n×n doubles once, for the largest block
  double diagonal_copies = 0.0;  // doubles per diagonal entry
  double schur_copies = 0.0;     // v×v doubles over v variables
  double bytes_per_nonzero = 0.0;  // per coefficient entry, in the solver's own form
  double bytes_per_block_variable = 0.0;  // per (block, variable) pair
};

// One transient part: the block form and `solver`'s workspace for `shape`
// at these costs.
MemoryPlan InteriorPointMemory(const std::string& solver, const InteriorPointCosts& costs,
                               const ProgramShape& shape);

// 1000 -> "1000", 2.5e9 -> "2.5e+09".
std::string CountText(double x);

}  // namespace gig::sdp
