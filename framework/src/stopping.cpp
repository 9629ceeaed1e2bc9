#include "gig/stopping.h"

#include <string>

namespace gig {

namespace {

// The same solver, of the same family, checking the flag before every solve.
class StoppableConic : public ConicSolver {
 public:
  StoppableConic(std::shared_ptr<Solver> inner, const StopFlag* flag)
      : holder_(std::move(inner)), inner_(AsConic(*holder_)), flag_(flag) {}
  SolveResult Solve(const ConvexProgram& program) override {
    ThrowIfStopRequested(flag_);
    return inner_.Solve(program);
  }

 private:
  std::shared_ptr<Solver> holder_;
  ConicSolver& inner_;
  const StopFlag* flag_;
};

class StoppableNonlinear : public NonlinearSolver {
 public:
  StoppableNonlinear(std::shared_ptr<Solver> inner, const StopFlag* flag)
      : holder_(std::move(inner)), inner_(AsNonlinear(*holder_)), flag_(flag) {}
  NonlinearResult Solve(const NonlinearProgram& program) override {
    ThrowIfStopRequested(flag_);
    return inner_.Solve(program);
  }

 private:
  std::shared_ptr<Solver> holder_;
  NonlinearSolver& inner_;
  const StopFlag* flag_;
};

}  // namespace

Interrupted::Interrupted(int signal)
    : Error("stopped by signal " + std::to_string(signal)), signal_(signal) {}
Interrupted::~Interrupted() = default;

void ThrowIfStopRequested(const StopFlag* flag) {
  if (flag == nullptr) return;
  const int signal = flag->load();
  if (signal != 0) throw Interrupted(signal);
}

std::shared_ptr<Solver> StoppableSolver(std::shared_ptr<Solver> solver, const StopFlag* flag) {
  if (flag == nullptr) return solver;
  if (solver->Family() == ProgramClass::kConic)
    return std::make_shared<StoppableConic>(std::move(solver), flag);
  return std::make_shared<StoppableNonlinear>(std::move(solver), flag);
}

}  // namespace gig
