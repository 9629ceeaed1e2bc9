// gig::SdpaSolver: the gig::Solver implemented with SDPA 7.3 (libsdpa-dev), a
// primal-dual interior-point solver for semidefinite programs (M. Yamashita,
// K. Fujisawa, M. Kojima, "Implementation and evaluation of SDPA 6.0",
// Optim. Methods Softw. 18, 2003).
//
// The program is first reduced to block form (block_form.h: SOC constraints as
// arrow LMI blocks, linear inequalities and 1×1 LMIs as one diagonal block,
// equalities eliminated), exactly as for CSDP. SDPA's primal is
//   (P) min Σᵢ cᵢxᵢ  s.t.  X = Σᵢ Fᵢxᵢ − F0 ⪰ 0,
// so our program is SDPA's PRIMAL with x = z, c = −(our objective), Fᵢ = our
// Fᵢ and F0 = −(our constant): matrix blocks are SDPA "SDP" blocks and the
// diagonal block is an SDPA "LP" block.
//
// SDPA's answer is its phase. pdOPT is optimal. pdFEAS (both feasible, gap
// not closed: SDPA 7.3 also stops there when its primal objective falls below
// its dual one, "strange behaviour") is accepted as optimal only when the
// relative gap |p − d| / max(1, (|p| + |d|)/2) is at most `accept_gap`, and the
// message says so; otherwise it is an iteration limit (if reached) or a
// failure. pUNBD and pFEAS_dINF mean our program is unbounded; dUNBD,
// pINF_dFEAS and pdINF that it is infeasible. (pUNBD is SDPA's primal
// objective below `lowerBound`, i.e. our maximum above −lowerBound.)
//
// Nothing is printed: SDPA's display and result files are off and the
// messages SDPA writes on std::cout are captured and appended to the result's
// message. Solves are serialised by the native numerics lock
// (gig/native_lock.h: SDPA and its MUMPS are not re-entrant), SDPA runs one thread, and OpenBLAS, when present, runs
// single-threaded during a solve.
#pragma once

#include "gig/option_binding.h"
#include "gig/program_memory.h"
#include "gig/solver.h"

namespace gig {

// SDPA's own parameters (param.sdpa), with the defaults of SDPA's
// PARAMETER_DEFAULT set, and gig's acceptance rule for pdFEAS.
struct SdpaOptions {
  int maxIteration = 100;     // iteration limit
  double epsilonStar = 1e-7;  // relative duality gap tolerance (pdOPT)
  double lambdaStar = 1e2;    // initial point scale: X = Y = lambdaStar·I
  double omegaStar = 2.0;     // how far the infeasibility may grow, > 1
  double lowerBound = -1e5;   // primal objective below: pUNBD (our max > −lowerBound)
  double upperBound = 1e5;    // dual objective above: dUNBD
  double betaStar = 0.1;      // centring parameter, feasible iterates
  double betaBar = 0.2;       // centring parameter, infeasible iterates
  double gammaStar = 0.9;     // fraction of the step to the boundary
  double epsilonDash = 1e-7;  // relative feasibility tolerance
  double accept_gap = 1e-6;   // pdFEAS accepted as optimal at or below this gap
};

// Its keys, meanings, ranges and rules, once (sdpa_options.cpp).
const OptionBinding<SdpaOptions>& SdpaOptionBinding();

class SdpaSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  // Throws SolverError when an option is out of its meaningful range.
  explicit SdpaSolver(const SdpaOptions& options = {});

  const SdpaOptions& options() const { return options_; }

  // Thread-safe: concurrent calls are serialised around the SDPA call itself.
  SolveResult Solve(const ConvexProgram& program) override;
  // Its block form and SDPA's dense copies of each block (sdpa_memory.cpp).
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override;

 private:
  SdpaOptions options_;
};

}  // namespace gig
