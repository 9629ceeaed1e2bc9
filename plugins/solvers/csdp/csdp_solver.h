// gig::CsdpSolver: the gig::Solver implemented with CSDP 6.2 (libsdp-dev), an
// interior-point solver for semidefinite programs (B. Borchers, "CSDP, a C
// library for semidefinite programming", Optim. Methods Softw. 11, 1999).
//
// Translation of the neutral program (see gig/convex_program.h; the reduction
// to blocks is shared with the SDPA plugin, plugins/solvers/block_form)
//
//   maximise cᵀy  s.t.  F0ₖ + Σᵢ yᵢFᵢₖ ⪰ 0,  ‖Aₖy + bₖ‖ ≤ gₖᵀy + hₖ,  Gy ≤ h,  Ey = f
//
// into CSDP's pair   (P) max tr(CX)  s.t. tr(AᵢX) = aᵢ, X ⪰ 0
//                    (D) min aᵀy     s.t. Σᵢ yᵢAᵢ − C = Z ⪰ 0 :
// our program is CSDP's DUAL, with a = −c, Aᵢ = Fᵢ and C = −F0 block by block.
//   - each LMI of size ≥ 2 is a MATRIX block; LMIs of size 1, linear
//     inequalities (entries h − Gy) and empty cones form one DIAG block;
//   - a cone ‖Ay + b‖ ≤ t, t = gᵀy + h, is the arrow block [[t I, Ay+b], [(Ay+b)ᵀ, t]];
//   - equalities are eliminated first: y = y0 + N z, N an orthonormal basis of
//     null(E) from an SVD with a relative rank tolerance; inconsistent → infeasible;
//   - a variable (of z) that appears in no block is fixed at 0 and dropped; with a
//     nonzero objective coefficient the program is unbounded (if feasible at all).
// Consequently CSDP's "primal infeasible" (code 1) means our program is
// unbounded and its "dual infeasible" (code 2) means ours is infeasible.
//
// Nothing is printed (printlevel 0, no param.csdp is read), all CSDP storage is
// freed after each solve, solves are serialised by the native numerics lock
// (gig/native_lock.h: CSDP is not re-entrant), and OpenBLAS, when present, runs single-threaded during a solve.
#pragma once

#include "gig/option_binding.h"
#include "gig/program_memory.h"
#include "gig/solver.h"

namespace gig {

// CSDP's own parameters (struct paramstruc), with CSDP's defaults (those
// initparams() uses when there is no param.csdp file). See the CSDP user's guide.
struct CsdpOptions {
  double axtol = 1e-8;       // relative primal infeasibility tolerance, ‖A(X) − a‖
  double atytol = 1e-8;      // relative dual infeasibility tolerance, ‖A'(y) − C − Z‖
  double objtol = 1e-8;      // relative duality gap tolerance
  double pinftol = 1e8;      // threshold to declare CSDP's primal infeasible
  double dinftol = 1e8;      // threshold to declare CSDP's dual infeasible
  int maxiter = 100;         // iteration limit
  double minstepfrac = 0.90;  // smallest fraction of the step to the boundary
  double maxstepfrac = 0.97;  // largest fraction of the step to the boundary
  double minstepp = 1e-8;    // primal line-search failure threshold
  double minstepd = 1e-8;    // dual line-search failure threshold
  int usexzgap = 1;          // 1: gap = tr(XZ); 0: gap = dual − primal objective
  int tweakgap = 0;          // 1 (with usexzgap 0): fix a negative gap at the end
  int affine = 0;            // 1: primal-dual affine steps only (no centring)
  double perturbobj = 1;     // > 0: perturb the objective slightly (stability)
  int fastmode = 0;          // 1: faster, less accurate (skips refinement)
};

// Its keys, meanings, ranges and rules, once (csdp_options.cpp).
const OptionBinding<CsdpOptions>& CsdpOptionBinding();

class CsdpSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  // Throws SolverError when an option is out of its meaningful range.
  explicit CsdpSolver(const CsdpOptions& options = {});

  const CsdpOptions& options() const { return options_; }

  // Thread-safe: concurrent calls are serialised around the CSDP call itself.
  SolveResult Solve(const ConvexProgram& program) override;
  // Its block form and CSDP's dense copies of each block (csdp_memory.cpp).
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override;

 private:
  CsdpOptions options_;
};

}  // namespace gig
