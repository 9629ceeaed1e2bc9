// What CSDP holds while it solves a program of a given shape
// (gig/program_memory.h): the block form (block_form_memory.h) and CSDP's
// own storage. RunCsdp (csdp_solver.cpp) allocates per matrix block C, X, Z,
// work1–3, Zi, dZ, dX in full and bestx, bestz, cholxinv, cholzinv packed
// (11 copies), and sdp() more inside. The costs are fitted to the peak
// resident memory of single solves of programs of the operator's shape (2–4
// blocks of 300–1000 rows, 41–1601 variables, up to 800 cones and 20,000
// rows) and checked on whole runs (docs/performance.md, "Memory estimate").
#include "block_form_memory.h"
#include "csdp_solver.h"

namespace gig {

namespace {

constexpr sdp::InteriorPointCosts kCsdpCosts{
    /*fixed_bytes=*/1.5 * 1024 * 1024,  // measured 1.0 above the rest on 60 rows
    /*dense_copies=*/13.5,         // measured 14.0–14.3 per block, the block form's 1 among them
    /*largest_block_copies=*/1.0,  // one block alone: 15.3
    /*diagonal_copies=*/48.0,      // 430 bytes per linear row, measured
    /*schur_copies=*/2.0,          // O and what sdp() derives from it
    /*bytes_per_nonzero=*/16.0,    // value and two indices per upper entry
    /*bytes_per_block_variable=*/104.0,  // measured 215–221 bytes per cone and variable
};

}  // namespace

MemoryPlan CsdpSolver::WorkingMemory(const ProgramShape& shape) const {
  return sdp::InteriorPointMemory("CSDP", kCsdpCosts, shape);
}

}  // namespace gig
