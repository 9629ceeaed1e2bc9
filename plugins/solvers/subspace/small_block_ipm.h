// gig::sdp::SolveSmallBlocks: a primal-dual interior-point method for the
// restricted programs of the subspace solver, whose blocks are all small (a
// restricted LMI of a few dozen rows, the 3 × 3 arrow blocks of the move-limit
// cones, one diagonal block of linear rows) while the variables are hundreds.
// CSDP and SDPA spend most of such a solve on per-block overhead (SDPA starts a
// thread per block and iteration, CSDP forms the Schur complement entry by
// entry); here each block's part of the Schur complement is one dense product
// (M = ÃᵀÃ, Ãⱼ = L_S⁻¹ Fⱼ L_X), and the block-diagonal rest is a few flops.
//
// The method: the HKM direction (as CSDP's) with Mehrotra's predictor–
// corrector, separate primal and dual step lengths, an infeasible start
// X = aI, S = bI (CSDP's scaling). The program is the block form's
//   maximise cᵀz  s.t.  S(z) = F0 + Σⱼ zⱼ Fⱼ ⪰ 0   (each block),
// its dual  minimise ⟨F0, X⟩  s.t.  ⟨Fⱼ, X⟩ = −cⱼ,  X ⪰ 0,  so that
// ⟨F0, X⟩ − cᵀz = ⟨S, X⟩ ≥ 0 and ⟨F0, X⟩ bounds the maximum from above.
// It decides neither infeasibility nor unboundedness: a solve that does not
// reach its tolerances reports kFailed, and the caller hands the program to a
// general solver (docs/model.md §2b).
#pragma once

#include <string>

#include "gig/convex_program.h"
#include "gig/solver.h"

namespace gig::sdp {

// How the Schur complement M is solved each iteration: formed and
// factorised (kDense), as D + CᵀC without forming it (kLowRank,
// low_rank_schur.h), or by the first where the restricted blocks' rows are
// few against the variables (kAuto: docs/model.md §2b).
enum class SchurMethod { kAuto, kDense, kLowRank };

struct SmallBlockOptions {
  double tolerance = 1e-9;   // relative primal and dual infeasibility, relative gap
  int max_iterations = 80;
  SchurMethod schur = SchurMethod::kAuto;
};

// The optimum of `program` (y, cᵀy, the dual bound), or kFailed with a reason.
SolveResult SolveSmallBlocks(const ConvexProgram& program, const SmallBlockOptions& options = {});

}  // namespace gig::sdp
