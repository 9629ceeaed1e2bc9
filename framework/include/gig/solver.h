// Solvers, in families by the class of program they solve (as CasADi splits
// `conic` from `nlpsol`):
//   ConicSolver      the optimum of a ConvexProgram (SDP, SOCP, LP): csdp, sdpa, auto
//   NonlinearSolver  a local optimum of a NonlinearProgram: ipopt
// A plugin of kind "solver" is one of them; its PluginSpec names its family
// ("conic", "nonlinear") and whether it is the family's default. The engine
// checks at composition that each player's program class is the solver's.
// Implementations live in plugins/solvers/<name>/ and are the only code that
// includes a solver's header.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "gig/convex_program.h"
#include "gig/nonlinear_program.h"
#include "gig/interface_version.h"
#include "gig/plugin_object.h"
#include "gig/program_class.h"

namespace gig {

enum class SolveStatus {
  kOptimal,          // solved to the requested tolerance
  kReducedAccuracy,  // solver stopped near the optimum (e.g. CSDP code 3)
  kInfeasible,       // the program has no feasible point
  kUnbounded,        // the objective is unbounded
  kIterationLimit,   // stopped at the iteration limit
  kFailed,           // numerical failure or any other error
};

const char* ToString(SolveStatus status);

// True when the solution may be used (optimal or reduced accuracy).
inline bool IsUsable(SolveStatus s) {
  return s == SolveStatus::kOptimal || s == SolveStatus::kReducedAccuracy;
}

struct SolveResult {
  SolveStatus status = SolveStatus::kFailed;
  int solver_code = -1;         // the solver's own return code
  std::string solver_message;   // the solver's own words for that code
  Eigen::VectorXd y;            // the variables (empty unless usable)
  double objective = 0.0;       // cᵀy
  double dual_objective = 0.0;  // the solver's dual bound, where it has one
  int iterations = 0;
  double seconds = 0.0;
};

// A nonlinear solve: y holds x, objective f(x); `multipliers` the constraint
// multipliers λ of L = f + Σⱼ λⱼ gⱼ (see NonlinearProgram::KktResidual), and
// `max_violation` the largest bound or constraint violation at x.
struct NonlinearResult : SolveResult {
  Eigen::VectorXd multipliers;
  double max_violation = 0.0;
};

class GIG_API Solver : public PluginObject {
 public:
  static constexpr const char* kKind = "solver";
  static constexpr int kInterfaceVersion = interface_version::kSolver;

  ~Solver() override;
  // The class of program this solver solves (its family).
  virtual ProgramClass Family() const = 0;
};

class GIG_API ConicSolver : public Solver {
 public:
  ~ConicSolver() override;
  ProgramClass Family() const final { return ProgramClass::kConic; }
  // Safe from several threads at once; native calls hold gig::NativeNumericsLock (native_lock.h).
  virtual SolveResult Solve(const ConvexProgram& program) = 0;
};

class GIG_API NonlinearSolver : public Solver {
 public:
  ~NonlinearSolver() override;
  ProgramClass Family() const final { return ProgramClass::kNonlinear; }
  // A local optimum of `program`. Same thread-safety as ConicSolver::Solve.
  virtual NonlinearResult Solve(const NonlinearProgram& program) = 0;
};

// `solver` as the family a player declared. Composition has checked the
// family, so a mismatch is a bug: SolverError naming both families.
ConicSolver& AsConic(Solver& solver);
NonlinearSolver& AsNonlinear(Solver& solver);

}  // namespace gig
