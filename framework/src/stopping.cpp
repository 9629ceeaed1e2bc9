#include "gig/stopping.h"

#include <string>

namespace gig {

namespace {

class Stoppable : public Solver {
 public:
  Stoppable(std::shared_ptr<Solver> inner, const StopFlag* flag)
      : inner_(std::move(inner)), flag_(flag) {}
  SolveResult Solve(const ConvexProgram& program) override {
    ThrowIfStopRequested(flag_);
    return inner_->Solve(program);
  }
  NonlinearResult SolveNonlinear(const NonlinearProgram& program) override {
    ThrowIfStopRequested(flag_);
    return inner_->SolveNonlinear(program);
  }

 private:
  std::shared_ptr<Solver> inner_;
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
  return std::make_shared<Stoppable>(std::move(solver), flag);
}

}  // namespace gig
