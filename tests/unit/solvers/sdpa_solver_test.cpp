// SDPA-specific behaviour of gig::SdpaSolver: its phases on programs whose
// answer is known, the acceptance rule for pdFEAS, SDPA's own messages kept
// off stdout and in the result, its bounds, options checked. What every SDP
// solver must do is tested in sdp_solver_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "gig/error.h"
#include "sdpa_solver.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

constexpr double kTol = 1e-6;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SdpaSolverTest, OptimalPhaseIsReportedByName) {
  std::mt19937 rng(7);
  const Eigen::MatrixXd m = RandomSymmetric(6, rng);
  const SolveResult r = SdpaSolver().Solve(MinEigenvalueProgram(m));
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.y(0), MinEigenvalue(m), kTol);
  EXPECT_TRUE(Contains(r.solver_message, "SDPA pdOPT") || Contains(r.solver_message, "SDPA pdFEAS"))
      << r.solver_message;
}

TEST(SdpaSolverTest, PdFeasIsAcceptedOnlyWithinTheGapAndSaysSo) {
  // The LP below stops at pdFEAS; whatever the phase, an accepted pdFEAS
  // must say so and meet the gap, and with accept_gap 0 it is never optimal.
  const ConvexProgram lp = SmallLp();
  const SolveResult r = SdpaSolver().Solve(lp);
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.objective, 11.5, kTol);
  if (Contains(r.solver_message, "pdFEAS")) {
    EXPECT_TRUE(Contains(r.solver_message, "accepted as optimal: relative gap")) << r.solver_message;
    const double gap = std::abs(r.dual_objective - r.objective) /
                       std::max(1.0, 0.5 * (std::abs(r.dual_objective) + std::abs(r.objective)));
    EXPECT_LE(gap, SdpaOptions{}.accept_gap);

    SdpaOptions strict;
    strict.accept_gap = 0.0;
    const SolveResult s = SdpaSolver(strict).Solve(lp);
    EXPECT_NE(s.status, SolveStatus::kOptimal) << s.solver_message;
    EXPECT_TRUE(Contains(s.solver_message, "not accepted")) << s.solver_message;
    EXPECT_EQ(s.y.size(), 0);
  }
}

TEST(SdpaSolverTest, InfeasibleAndUnboundedPhases) {
  const SolveResult i = SdpaSolver().Solve(InfeasibleLmiProgram());
  EXPECT_EQ(i.status, SolveStatus::kInfeasible) << i.solver_message;
  EXPECT_TRUE(Contains(i.solver_message, "pINF_dFEAS") || Contains(i.solver_message, "dUNBD") ||
              Contains(i.solver_message, "pdINF"))
      << i.solver_message;

  const SolveResult u = SdpaSolver().Solve(UnboundedLmiProgram());
  EXPECT_EQ(u.status, SolveStatus::kUnbounded) << u.solver_message;
  EXPECT_TRUE(Contains(u.solver_message, "pUNBD") || Contains(u.solver_message, "pFEAS_dINF"))
      << u.solver_message;
}

TEST(SdpaSolverTest, OptimumBeyondSdpaBoundsIsNeverAWrongOptimum) {
  // max y s.t. y ≤ u with u beyond SDPA's default bounds (±1e5 on its
  // objectives, its unboundedness criterion): the answer is either the
  // optimum or a status that is not usable, never a wrong number.
  for (double u : {1e3, 1e6, 1e8}) {
    ConvexProgram program(1);
    program.objective()(0) = 1.0;
    program.AddInequality(Row({1}), u);
    program.AddInequality(Row({-1}), 0.0);
    const SolveResult r = SdpaSolver().Solve(program);
    if (IsUsable(r.status)) {
      EXPECT_NEAR(r.y(0), u, kTol * u) << r.solver_message;
    } else {
      EXPECT_EQ(r.y.size(), 0) << r.solver_message;
    }
    if (u == 1e3) EXPECT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;

    // With the bound moved out of the way the optimum is found.
    SdpaOptions wide;
    wide.lowerBound = -1e10;
    const SolveResult w = SdpaSolver(wide).Solve(program);
    ASSERT_EQ(w.status, SolveStatus::kOptimal) << w.solver_message;
    EXPECT_NEAR(w.y(0), u, kTol * u);
  }
}

TEST(SdpaSolverTest, IterationLimitIsReportedWithTheLimit) {
  std::mt19937 rng(9);
  SdpaOptions options;
  options.maxIteration = 2;
  const SolveResult r = SdpaSolver(options).Solve(MinEigenvalueProgram(RandomSymmetric(8, rng)));
  EXPECT_EQ(r.status, SolveStatus::kIterationLimit) << r.solver_message;
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(Contains(r.solver_message, "maximum iterations (2) reached")) << r.solver_message;
}

TEST(SdpaSolverTest, SdpaMessagesGoToTheResultNotToStdout) {
  // SDPA writes its unboundedness diagnosis ("... criteria") on std::cout.
  const ConvexProgram unbounded = UnboundedLmiProgram();
  testing::internal::CaptureStdout();
  const SolveResult lp = SdpaSolver().Solve(SmallLp());
  const SolveResult u = SdpaSolver().Solve(unbounded);
  std::fflush(stdout);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_TRUE(Contains(u.solver_message, "(SDPA said: ")) << u.solver_message;
  EXPECT_TRUE(Contains(u.solver_message, "criteria")) << u.solver_message;
  // Whatever SDPA said is kept, on one line.
  EXPECT_EQ(lp.solver_message.find('\n'), std::string::npos) << lp.solver_message;
  EXPECT_EQ(u.solver_message.find('\n'), std::string::npos) << u.solver_message;
}

TEST(SdpaSolverTest, InvalidOptionsAreRejected) {
  SdpaOptions options;
  options.maxIteration = 0;
  EXPECT_THROW(SdpaSolver{options}, SolverError);
  options = {};
  options.epsilonStar = 0.0;
  EXPECT_THROW(SdpaSolver{options}, SolverError);
  options = {};
  options.betaStar = 0.5;  // above betaBar
  EXPECT_THROW(SdpaSolver{options}, SolverError);
  options = {};
  options.lowerBound = 1e6;  // above upperBound
  EXPECT_THROW(SdpaSolver{options}, SolverError);
}

}  // namespace
}  // namespace gig
