// The Solver interface: the optimum of a ConvexProgram and, for solvers that
// handle them, of a NonlinearProgram (a local optimum). Implementations live in
// plugins/solvers/<name>/ and are the only code that includes a solver header.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "gig/convex_program.h"
#include "gig/nonlinear_program.h"
#include "gig/plugin_object.h"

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

// The class of program a player's best response hands the solver: conic
// (ConvexProgram: LMIs, an SDP) or nonlinear (NonlinearProgram). Players and
// solvers declare theirs so that a mismatch is a config error at composition.
enum class ProgramClass { kConic, kNonlinear };
const char* ToString(ProgramClass program_class);  // "conic (SDP)", "nonlinear"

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
  ~Solver() override;
  // Safe from several threads at once; native calls hold gig::NativeNumericsLock (native_lock.h).
  virtual SolveResult Solve(const ConvexProgram& program) = 0;
  // A local optimum of `program`. Same thread-safety. The default throws
  // SolverError: a solver that does not solve nonlinear programs says so.
  virtual NonlinearResult SolveNonlinear(const NonlinearProgram& program);
  // Whether this solver solves programs of `program_class`. The default,
  // conic only, matches the default SolveNonlinear.
  virtual bool Solves(ProgramClass program_class) const {
    return program_class == ProgramClass::kConic;
  }
};

}  // namespace gig
