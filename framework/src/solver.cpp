#include "gig/solver.h"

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

}  // namespace gig
