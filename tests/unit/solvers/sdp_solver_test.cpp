// Tests of every SDP solver plugin (sdp_solvers.h: CSDP, SDPA) against
// independent truth: eigenvalues from Eigen, LP vertices and cone optima
// worked out by hand, known infeasible and unbounded programs. Each test runs
// once per solver. The solver classes are constructed directly; nothing here
// goes through the plugin registry or parameter files. Solver-specific
// behaviour (return codes, options) is in <solver>_solver_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "gig/convex_program.h"
#include "gig/error.h"
#include "gig/solver.h"
#include "sdp_solvers.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing_solvers::MakeSdpSolver;

constexpr double kTol = 1e-6;

// One test per solver: GetParam() is the solver's name.
class SdpSolverTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Solver> Make(int max_iterations = 0) const {
    return MakeSdpSolver(GetParam(), max_iterations);
  }
  SolveResult Solve(const ConvexProgram& program) const { return AsConic(*Make()).Solve(program); }
};

void ExpectSolvedFeasibly(const ConvexProgram& program, const SolveResult& r) {
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  ASSERT_EQ(r.y.size(), program.num_variables());
  EXPECT_LE(program.MaxViolation(r.y), kTol);
  EXPECT_NEAR(r.objective, program.objective().dot(r.y), 1e-12);
  // The dual bound closes the gap at an optimum.
  EXPECT_NEAR(r.dual_objective, r.objective, kTol * (1.0 + std::abs(r.objective)));
}

TEST_P(SdpSolverTest, MaximisedShiftEqualsMinimumEigenvalue) {
  std::mt19937 rng(7);
  auto solver = Make();
  for (int n : {2, 5, 12}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const ConvexProgram program = MinEigenvalueProgram(m);
    const SolveResult r = AsConic(*solver).Solve(program);
    ExpectSolvedFeasibly(program, r);
    EXPECT_NEAR(r.y(0), MinEigenvalue(m), kTol) << "size " << n;
    EXPECT_NEAR(r.dual_objective, r.objective, kTol);
    EXPECT_GT(r.iterations, 0);
    EXPECT_LE(r.iterations, testing_solvers::kDefaultMaxIterations);
    EXPECT_GE(r.seconds, 0.0);
  }
}

TEST_P(SdpSolverTest, LinearProgramReachesHandComputedVertex) {
  const ConvexProgram program = SmallLp();
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 3.5, kTol);
  EXPECT_NEAR(r.y(1), 0.5, kTol);
  EXPECT_NEAR(r.objective, 11.5, kTol);
}

TEST_P(SdpSolverTest, UnitBallConeMaximisesAlongObjective) {
  // max cᵀy  s.t.  ‖y‖ ≤ 1  gives y = c/‖c‖, value ‖c‖.
  ConvexProgram program(3);
  program.objective() << 1.0, -2.0, 2.0;
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Identity(3, 3);
  cone.b = Eigen::VectorXd::Zero(3);
  cone.g = Eigen::VectorXd::Zero(3);
  cone.h = 1.0;
  program.AddCone(cone);
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  const Eigen::VectorXd expected = program.objective() / 3.0;
  EXPECT_LE((r.y - expected).cwiseAbs().maxCoeff(), kTol);
  EXPECT_NEAR(r.objective, 3.0, kTol);
}

TEST_P(SdpSolverTest, ShiftedConeWithAffineRightHandSide) {
  // ‖y − p‖ ≤ 1 + 0·y written as ‖I y − p‖ ≤ 1, max eᵀ₁y → y = p + e₁.
  ConvexProgram program(2);
  program.objective() << 1.0, 0.0;
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Identity(2, 2);
  cone.b = Eigen::Vector2d(-2.0, 3.0);
  cone.g = Eigen::VectorXd::Zero(2);
  cone.h = 1.0;
  program.AddCone(cone);
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 3.0, kTol);
  EXPECT_NEAR(r.y(1), -3.0, kTol);
}

TEST_P(SdpSolverTest, EqualitiesAreHonoured) {
  // SmallLp with x − 2y = 2: x = 2 + 2y, so y ≤ min(2/3, 0.8, 0.75) and the
  // objective 6 + 8y peaks at y = 2/3, x = 10/3, value 34/3.
  ConvexProgram program = SmallLp();
  program.AddEquality(Row({1, -2}), 2.0);
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 10.0 / 3.0, kTol);
  EXPECT_NEAR(r.y(1), 2.0 / 3.0, kTol);
  EXPECT_NEAR(r.objective, 34.0 / 3.0, kTol);
  EXPECT_NEAR(r.y(0) - 2.0 * r.y(1), 2.0, 1e-9);
}

TEST_P(SdpSolverTest, RedundantConsistentEqualitiesGiveTheSameOptimum) {
  ConvexProgram program = SmallLp();
  program.AddEquality(Row({1, -2}), 2.0);
  program.AddEquality(Row({-2, 4}), -4.0);  // the same plane, scaled
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 10.0 / 3.0, kTol);
  EXPECT_NEAR(r.y(1), 2.0 / 3.0, kTol);
}

TEST_P(SdpSolverTest, InconsistentEqualitiesAreInfeasible) {
  ConvexProgram program = SmallLp();
  program.AddEquality(Row({1, -2}), 2.0);
  program.AddEquality(Row({2, -4}), 5.0);  // parallel plane: no common point
  const SolveResult r = Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);
}

TEST_P(SdpSolverTest, EqualitiesThatFixEveryVariableAreCheckedWithoutTheSolver) {
  ConvexProgram feasible = SmallLp();
  feasible.AddEquality(Row({1, 0}), 1.0);
  feasible.AddEquality(Row({0, 1}), 1.0);
  const SolveResult r = Solve(feasible);
  ExpectSolvedFeasibly(feasible, r);
  EXPECT_NEAR(r.y(0), 1.0, 1e-12);
  EXPECT_NEAR(r.y(1), 1.0, 1e-12);

  ConvexProgram infeasible = SmallLp();
  infeasible.AddEquality(Row({1, 0}), 5.0);  // x = 5 > 3.5
  infeasible.AddEquality(Row({0, 1}), 0.0);
  EXPECT_EQ(Solve(infeasible).status, SolveStatus::kInfeasible);
}

TEST_P(SdpSolverTest, EqualityConstrainedEigenvalueProblem) {
  // max t s.t. M − tI ⪰ 0 with an extra variable s, tied by s − t = 1 and
  // entering nothing else: t is still λ_min(M) and s = t + 1.
  std::mt19937 rng(11);
  const Eigen::MatrixXd m = RandomSymmetric(4, rng);
  ConvexProgram program(2);
  program.objective() << 1.0, 0.0;
  program.AddLmi(ShiftedBlock(m, 2, 0));
  program.AddEquality(Row({-1, 1}), 1.0);
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), MinEigenvalue(m), kTol);
  EXPECT_NEAR(r.y(1), r.y(0) + 1.0, 1e-9);
}

TEST_P(SdpSolverTest, InfeasibleLmiIsReportedInfeasible) {
  const SolveResult r = Solve(InfeasibleLmiProgram());
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);
}

TEST_P(SdpSolverTest, UnboundedLmiIsReportedUnbounded) {
  const SolveResult r = Solve(UnboundedLmiProgram());
  EXPECT_EQ(r.status, SolveStatus::kUnbounded) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);
}

TEST_P(SdpSolverTest, InfeasibleLinearProgramIsReportedInfeasible) {
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  program.AddInequality(Row({1}), -1.0);   // y ≤ −1
  program.AddInequality(Row({-1}), -1.0);  // y ≥ 1
  EXPECT_EQ(Solve(program).status, SolveStatus::kInfeasible);
}

TEST_P(SdpSolverTest, VariableInNoConstraintWithZeroObjectiveIsFixedAtZero) {
  ConvexProgram program(3);  // y1 appears nowhere and costs nothing
  program.objective() << 1.0, 0.0, -1.0;
  program.AddInequality(Row({1, 0, 0}), 2.0);
  program.AddInequality(Row({0, 0, -1}), 1.0);  // y2 ≥ −1
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 2.0, kTol);
  EXPECT_EQ(r.y(1), 0.0);
  EXPECT_NEAR(r.y(2), -1.0, kTol);
}

TEST_P(SdpSolverTest, ProgramWithoutConstraintsOrObjectiveIsSolvedAtZero) {
  ConvexProgram program(2);
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_EQ(r.y, Eigen::VectorXd::Zero(2));
}

TEST_P(SdpSolverTest, VariableInNoConstraintWithObjectiveIsUnbounded) {
  ConvexProgram program(2);
  program.objective() << 1.0, 0.5;  // y1 is free and improves the objective
  program.AddInequality(Row({1, 0}), 2.0);
  const SolveResult r = Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kUnbounded) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);

  ConvexProgram only_free(1);
  only_free.objective()(0) = -1.0;
  EXPECT_EQ(Solve(only_free).status, SolveStatus::kUnbounded);
}

TEST_P(SdpSolverTest, FreeImprovingVariableDoesNotHideInfeasibility) {
  ConvexProgram program(2);
  program.objective() << 0.0, 1.0;
  program.AddInequality(Row({1, 0}), -1.0);
  program.AddInequality(Row({-1, 0}), -1.0);
  EXPECT_EQ(Solve(program).status, SolveStatus::kInfeasible);
}

TEST_P(SdpSolverTest, ConcurrentSolvesMatchSequentialOnes) {
  std::mt19937 rng(2024);
  std::vector<ConvexProgram> programs;
  for (int i = 0; i < 100; ++i) {
    const int n = 3 + i % 6;
    ConvexProgram program(2);
    program.objective() << 1.0, 0.1;
    program.AddLmi(ShiftedBlock(RandomSymmetric(n, rng), 2, 0));
    program.AddInequality(Row({0, 1}), 1.0 + i);
    program.AddInequality(Row({1, -1}), 3.0);
    programs.push_back(std::move(program));
  }
  auto solver = Make();
  std::vector<SolveResult> sequential;
  for (const auto& p : programs) sequential.push_back(AsConic(*solver).Solve(p));

  std::vector<SolveResult> concurrent(programs.size());
  auto work = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) concurrent[i] = AsConic(*solver).Solve(programs[i]);
  };
  std::thread first(work, 0, 50);
  std::thread second(work, 50, 100);
  first.join();
  second.join();

  for (std::size_t i = 0; i < programs.size(); ++i) {
    ASSERT_EQ(sequential[i].status, SolveStatus::kOptimal) << i;
    ASSERT_EQ(concurrent[i].status, sequential[i].status) << i;
    ASSERT_EQ(concurrent[i].y.size(), 2);
    EXPECT_LE((concurrent[i].y - sequential[i].y).cwiseAbs().maxCoeff(), 1e-10) << i;
    EXPECT_EQ(concurrent[i].iterations, sequential[i].iterations) << i;
  }
}

TEST_P(SdpSolverTest, SolvesWriteNothingToStdout) {
  std::mt19937 rng(3);
  const ConvexProgram optimal = MinEigenvalueProgram(RandomSymmetric(6, rng));

  // gtest captures file descriptor 1, so C stdio, iostreams and writes of
  // the solver libraries are all caught.
  testing::internal::CaptureStdout();
  Solve(optimal);
  Solve(SmallLp());
  AsConic(*Make(/*max_iterations=*/1)).Solve(optimal);
  {
    ConvexProgram infeasible(1);
    infeasible.AddInequality(Row({1}), -1.0);
    infeasible.AddInequality(Row({-1}), -1.0);
    Solve(infeasible);
  }
  std::fflush(stdout);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST_P(SdpSolverTest, OneIterationIsNeverReportedOptimalWithAWrongAnswer) {
  std::mt19937 rng(9);
  auto solver = Make(/*max_iterations=*/1);
  for (int n : {3, 8}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const SolveResult r = AsConic(*solver).Solve(MinEigenvalueProgram(m));
    EXPECT_NE(r.status, SolveStatus::kOptimal) << r.solver_message;
    EXPECT_EQ(r.status, SolveStatus::kIterationLimit) << r.solver_message;
    EXPECT_EQ(r.iterations, 1);
    EXPECT_EQ(r.y.size(), 0);
  }
}

TEST_P(SdpSolverTest, BlockOfSizeOne) {
  // [2 − y] ⪰ 0 and [y + 5] ⪰ 0: max y = 2, min y = −5.
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  const LmiBlock upper = LmiBlock::FromDense(Eigen::MatrixXd::Constant(1, 1, 2.0),
                                             {Eigen::MatrixXd::Constant(1, 1, -1.0)}, "upper");
  const LmiBlock lower = LmiBlock::FromDense(Eigen::MatrixXd::Constant(1, 1, 5.0),
                                             {Eigen::MatrixXd::Constant(1, 1, 1.0)}, "lower");
  program.AddLmi(upper);
  program.AddLmi(lower);
  SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 2.0, kTol);

  program.objective()(0) = -1.0;
  r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), -5.0, kTol);
}

TEST_P(SdpSolverTest, MixedBlocksOfDifferentSizesBindAtTheSmallestEigenvalue) {
  // max t s.t. Mₖ − tI ⪰ 0 for blocks of sizes 1..5, ‖(t, u)‖ ≤ 10 and u ≤ 1:
  // t = minₖ λ_min(Mₖ) (the cone and the inequality are slack there).
  std::mt19937 rng(13);
  ConvexProgram program(2);
  program.objective() << 1.0, 0.01;
  double expected = 1e300;
  for (int n = 1; n <= 5; ++n) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng) + 2.0 * Eigen::MatrixXd::Identity(n, n);
    expected = std::min(expected, MinEigenvalue(m));
    program.AddLmi(ShiftedBlock(m, 2, 0));
  }
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Identity(2, 2);
  cone.b = Eigen::VectorXd::Zero(2);
  cone.g = Eigen::VectorXd::Zero(2);
  cone.h = 10.0;
  program.AddCone(cone);
  program.AddInequality(Row({0, 1}), 1.0);
  const SolveResult r = Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), expected, kTol);
  EXPECT_NEAR(r.y(1), 1.0, kTol);
}

TEST_P(SdpSolverTest, AllZeroConstantTerm) {
  // max −y1 − y2 s.t. [[y1, y3], [y3, y2]] ⪰ 0: F0 = 0 (an empty constant
  // matrix for the solver), optimum 0 at y = 0.
  ConvexProgram program(3);
  program.objective() << -1.0, -1.0, 0.0;
  const LmiBlock block = LmiBlock::FromDense(Eigen::MatrixXd::Zero(2, 2),
                                             {(Eigen::MatrixXd(2, 2) << 1, 0, 0, 0).finished(),
                                              (Eigen::MatrixXd(2, 2) << 0, 0, 0, 1).finished(),
                                              (Eigen::MatrixXd(2, 2) << 0, 1, 1, 0).finished()});
  program.AddLmi(block);
  const SolveResult r = Solve(program);
  ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
  EXPECT_LE(program.MaxViolation(r.y), kTol);
  EXPECT_NEAR(r.objective, 0.0, kTol);
}

INSTANTIATE_TEST_SUITE_P(AllSdpSolvers, SdpSolverTest,
                         ::testing::ValuesIn(testing_solvers::SdpSolverNames()),
                         testing_solvers::SolverName());

}  // namespace
}  // namespace gig
