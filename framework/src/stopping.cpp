#include "gig/stopping.h"

#include <string>

namespace gig {

namespace {

// The same solver, of the same family, checking the flag before every solve.
// Made only for a solver of `Family` (StoppableSolver asks Family()).
template <typename Family, typename Program, typename Result>
class Stoppable : public Family {
 public:
  Stoppable(std::shared_ptr<Solver> inner, const StopFlag* flag)
      : holder_(std::move(inner)), inner_(dynamic_cast<Family&>(*holder_)), flag_(flag) {}
  Result Solve(const Program& program) override {
    ThrowIfStopRequested(flag_);
    return inner_.Solve(program);
  }

 private:
  std::shared_ptr<Solver> holder_;
  Family& inner_;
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

namespace {
// Constant-initialised: a signal handler may be the first to touch it.
constinit StopFlag g_process_stop{0};
}  // namespace

StopFlag& ProcessStopFlag() { return g_process_stop; }

bool StopRequested() { return g_process_stop.load(std::memory_order_relaxed) != 0; }

void ThrowIfStopRequested() { ThrowIfStopRequested(&ProcessStopFlag()); }

std::shared_ptr<Solver> StoppableSolver(std::shared_ptr<Solver> solver, const StopFlag* flag) {
  if (flag == nullptr) return solver;
  if (solver->Family() == ProgramClass::kConic)
    return std::make_shared<Stoppable<ConicSolver, ConvexProgram, SolveResult>>(std::move(solver),
                                                                               flag);
  return std::make_shared<Stoppable<NonlinearSolver, NonlinearProgram, NonlinearResult>>(
      std::move(solver), flag);
}

}  // namespace gig
