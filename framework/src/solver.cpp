#include "gig/solver.h"

#include "gig/error.h"

namespace gig {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kReducedAccuracy: return "reduced-accuracy";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kUnbounded: return "unbounded";
    case SolveStatus::kIterationLimit: return "iteration-limit";
    case SolveStatus::kFailed: return "failed";
  }
  return "unknown";
}

const char* ToString(ProgramClass program_class) {
  switch (program_class) {
    case ProgramClass::kConic: return "conic (SDP)";
    case ProgramClass::kNonlinear: return "nonlinear";
  }
  return "unknown";
}

NonlinearResult Solver::SolveNonlinear(const NonlinearProgram&) {
  throw SolverError(
      "the configured solver does not solve nonlinear programs (choose one that does, e.g. "
      "solver: {plugin: ipopt})");
}

}  // namespace gig
