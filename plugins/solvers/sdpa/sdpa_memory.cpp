// What SDPA holds while it solves a program of a given shape
// (gig/program_memory.h): the block form (block_form_memory.h) and SDPA
// 7.3's own storage (the iterates, their steps, inverses and Cholesky
// factors, and work matrices per block). The costs are fitted to the peak
// resident memory of single solves of programs of the operator's shape (2–4
// blocks of 300–1000 rows, 41–1601 variables, up to 800 cones and 20,000
// rows) and checked on whole runs (docs/performance.md, "Memory estimate").
#include "block_form_memory.h"
#include "sdpa_solver.h"

namespace gig {

namespace {

constexpr sdp::InteriorPointCosts kSdpaCosts{
    /*fixed_bytes=*/3.5 * 1024 * 1024,  // measured 2.9 above the rest on 60 rows
    /*dense_copies=*/15.0,         // measured 15.6 per block, the block form's 1 among them
    /*largest_block_copies=*/4.0,  // one block alone: 20.0
    /*diagonal_copies=*/18.0,      // 190 bytes per linear row, measured
    /*schur_copies=*/2.0,
    /*bytes_per_nonzero=*/16.0,
    /*bytes_per_block_variable=*/104.0,  // measured 213–218 bytes per cone and variable
};

}  // namespace

MemoryPlan SdpaSolver::WorkingMemory(const ProgramShape& shape) const {
  return sdp::InteriorPointMemory("SDPA", kSdpaCosts, shape);
}

}  // namespace gig
