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
    case ProgramClass::kConic: return "conic (SDP, SOCP, LP)";
    case ProgramClass::kNonlinear: return "nonlinear";
  }
  return "unknown";
}

const char* FamilyName(ProgramClass program_class) {
  return program_class == ProgramClass::kConic ? "conic" : "nonlinear";
}

ConicSolver& AsConic(Solver& solver) {
  if (auto* conic = dynamic_cast<ConicSolver*>(&solver)) return *conic;
  throw SolverError(std::string("a conic program was handed to a ") + FamilyName(solver.Family()) +
                    " solver (choose a conic solver, e.g. solver: {plugin: csdp})");
}

NonlinearSolver& AsNonlinear(Solver& solver) {
  if (auto* nonlinear = dynamic_cast<NonlinearSolver*>(&solver)) return *nonlinear;
  throw SolverError(std::string("a nonlinear program was handed to a ") +
                    FamilyName(solver.Family()) +
                    " solver (choose a nonlinear solver, e.g. solver: {plugin: ipopt})");
}

}  // namespace gig
