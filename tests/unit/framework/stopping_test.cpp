// A stop request (a signal's flag) stops a run before its next solve.
#include <gtest/gtest.h>

#include <csignal>

#include "gig/stopping.h"

namespace gig {
namespace GIG_TEST_LOCAL {

class CountingSolver : public ConicSolver {
 public:
  SolveResult Solve(const ConvexProgram&) override {
    ++solves;
    return {};
  }
  int solves = 0;
};

TEST(StoppableSolver, SolvesUntilAskedToStopThenThrowsWithTheSignal) {
  auto inner = std::make_shared<CountingSolver>();
  StopFlag flag{0};
  const auto solver = StoppableSolver(inner, &flag);
  const ConvexProgram program(1);
  AsConic(*solver).Solve(program);
  EXPECT_EQ(inner->solves, 1);
  flag = SIGTERM;
  try {
    AsConic(*solver).Solve(program);
    ADD_FAILURE() << "no stop";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
  }
  EXPECT_EQ(inner->solves, 1);
}

TEST(StoppableSolver, WithoutAFlagIsTheSolverItself) {
  auto inner = std::make_shared<CountingSolver>();
  EXPECT_EQ(StoppableSolver(inner, nullptr), inner);
}

// The flag a plugin's search asks (gig/stopping.h): one for the process,
// set by the signal handlers.
TEST(ProcessStop, ASearchAskingTheProcessFlagThrowsTheSignalOnceItIsSet) {
  ASSERT_FALSE(StopRequested());
  ThrowIfStopRequested();  // not asked: nothing
  ProcessStopFlag() = SIGINT;
  EXPECT_TRUE(StopRequested());
  try {
    ThrowIfStopRequested();
    ADD_FAILURE() << "no stop";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
  }
  ProcessStopFlag() = 0;
  EXPECT_FALSE(StopRequested());
}

}  // namespace
}  // namespace gig
