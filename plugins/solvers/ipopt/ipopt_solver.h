// gig::IpoptSolver: the gig::Solver for nonlinear programs, implemented with
// Ipopt 3.11 (coinor-libipopt-dev; A. Wächter and L. T. Biegler, "On the
// implementation of an interior-point filter line-search algorithm for
// large-scale nonlinear programming", Math. Program. 106, 2006), linear
// solver MUMPS.
//
// A NonlinearProgram (see gig/nonlinear_program.h) maps one to one onto
// Ipopt's TNLP: bounds and constraint ranges as given (±∞ as Ipopt's ±1e19),
// dense Jacobian, and the exact Hessian of the Lagrangian when every function
// gives its Hessian (hessian: auto), else limited-memory BFGS.
//
// Nothing is printed (print_level 0, no banner, no ipopt.opt is read), solves
// are serialised by the native numerics lock (gig/native_lock.h: Ipopt with
// Debian's sequential MUMPS is not re-entrant), and the answer is checked positively: a usable status is
// reported only when Ipopt says it succeeded AND the returned point is finite
// and within `feasibility_check` of every bound and constraint (with Debian's
// MUMPS a failed factorisation can look like success).
#pragma once

#include <memory>
#include <string>

#include "gig/option_binding.h"
#include "gig/solver.h"

namespace gig {

struct IpoptOptions {
  double tol = 1e-9;              // Ipopt's tol: scaled NLP error at the optimum
  double acceptable_tol = 1e-6;   // Ipopt's acceptable_tol (reported reduced-accuracy)
  double constr_viol_tol = 1e-9;  // Ipopt's constr_viol_tol: absolute constraint violation
  int max_iter = 3000;            // Ipopt's max_iter
  std::string hessian = "auto";   // auto | exact | limited-memory
  double feasibility_check = 1e-6;  // a "solved" point violating more than this is a failure
};

// Its keys, meanings, ranges and rules, once (ipopt_options.cpp).
const OptionBinding<IpoptOptions>& IpoptOptionBinding();

class IpoptSolver : public NonlinearSolver {
 public:
  // Throws SolverError when an option is out of its meaningful range.
  explicit IpoptSolver(const IpoptOptions& options = {});
  const IpoptOptions& options() const { return options_; }

  // Thread-safe: concurrent calls are serialised.
  NonlinearResult Solve(const NonlinearProgram& program) override;

 private:
  IpoptOptions options_;
  // Ipopt's application (options registry, journals), made once: making one
  // costs more than solving a small program. Used under the process-wide lock.
  struct Application;
  std::shared_ptr<Application> app_;
};

}  // namespace gig
