// Tests of gig::CsdpSolver (plugins/solvers/csdp) against independent truth:
// eigenvalues from Eigen, LP vertices and cone optima worked out by hand,
// known infeasible and unbounded programs. The solver class is constructed
// directly; nothing here goes through the plugin registry or parameter files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <vector>

#include "csdp_solver.h"
#include "gig/convex_program.h"
#include "gig/error.h"
#include "gig/solver.h"

namespace gig {
namespace {

constexpr double kTol = 1e-6;

Eigen::MatrixXd RandomSymmetric(int n, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
  return 0.5 * (a + a.transpose());
}

double MinEigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff();
}

// The LMI block  M − t·I ⪰ 0  in a program whose variable `t_index` is t.
LmiBlock ShiftedBlock(const Eigen::MatrixXd& m, int num_variables, int t_index) {
  LmiBlock block;
  block.constant = m;
  block.coefficients.assign(num_variables, Eigen::MatrixXd::Zero(m.rows(), m.cols()));
  block.coefficients[t_index] = -Eigen::MatrixXd::Identity(m.rows(), m.cols());
  return block;
}

// max t  s.t.  M − tI ⪰ 0: the optimum is λ_min(M).
ConvexProgram MinEigenvalueProgram(const Eigen::MatrixXd& m) {
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  program.AddLmi(ShiftedBlock(m, 1, 0));
  return program;
}

Eigen::RowVectorXd Row(std::initializer_list<double> values) {
  Eigen::RowVectorXd r(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) r(i++) = v;
  return r;
}

// max 3x + 2y  s.t.  x + y ≤ 4,  x + 3y ≤ 6,  x ≤ 3.5,  x, y ≥ 0.
// Vertices (0,0) (3.5,0) (3.5,0.5) (3,1) (0,2) with values 0, 10.5, 11.5, 11, 4:
// the optimum is the vertex (3.5, 0.5), value 11.5.
ConvexProgram SmallLp() {
  ConvexProgram program(2);
  program.objective() << 3.0, 2.0;
  program.AddInequality(Row({1, 1}), 4.0);
  program.AddInequality(Row({1, 3}), 6.0);
  program.AddInequality(Row({1, 0}), 3.5);
  program.AddInequality(Row({-1, 0}), 0.0);
  program.AddInequality(Row({0, -1}), 0.0);
  return program;
}

void ExpectSolvedFeasibly(const ConvexProgram& program, const SolveResult& r) {
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  ASSERT_EQ(r.y.size(), program.num_variables());
  EXPECT_LE(program.MaxViolation(r.y), kTol);
  EXPECT_NEAR(r.objective, program.objective().dot(r.y), 1e-12);
  // The dual bound closes the gap at an optimum.
  EXPECT_NEAR(r.dual_objective, r.objective, kTol * (1.0 + std::abs(r.objective)));
}

TEST(CsdpSolverTest, MaximisedShiftEqualsMinimumEigenvalue) {
  std::mt19937 rng(7);
  CsdpSolver solver;
  for (int n : {2, 5, 12}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const ConvexProgram program = MinEigenvalueProgram(m);
    const SolveResult r = solver.Solve(program);
    ExpectSolvedFeasibly(program, r);
    EXPECT_NEAR(r.y(0), MinEigenvalue(m), kTol) << "size " << n;
    EXPECT_NEAR(r.dual_objective, r.objective, kTol);
    EXPECT_EQ(r.solver_code, 0);
    EXPECT_GT(r.iterations, 0);
    EXPECT_LE(r.iterations, CsdpOptions{}.maxiter);
    EXPECT_GE(r.seconds, 0.0);
  }
}

TEST(CsdpSolverTest, LinearProgramReachesHandComputedVertex) {
  const ConvexProgram program = SmallLp();
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 3.5, kTol);
  EXPECT_NEAR(r.y(1), 0.5, kTol);
  EXPECT_NEAR(r.objective, 11.5, kTol);
}

TEST(CsdpSolverTest, UnitBallConeMaximisesAlongObjective) {
  // max cᵀy  s.t.  ‖y‖ ≤ 1  gives y = c/‖c‖, value ‖c‖.
  ConvexProgram program(3);
  program.objective() << 1.0, -2.0, 2.0;
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Identity(3, 3);
  cone.b = Eigen::VectorXd::Zero(3);
  cone.g = Eigen::VectorXd::Zero(3);
  cone.h = 1.0;
  program.AddCone(cone);
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  const Eigen::VectorXd expected = program.objective() / 3.0;
  EXPECT_LE((r.y - expected).cwiseAbs().maxCoeff(), kTol);
  EXPECT_NEAR(r.objective, 3.0, kTol);
}

TEST(CsdpSolverTest, ShiftedConeWithAffineRightHandSide) {
  // ‖y − p‖ ≤ 1 + 0·y written as ‖I y − p‖ ≤ 1, max eᵀ₁y → y = p + e₁.
  ConvexProgram program(2);
  program.objective() << 1.0, 0.0;
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Identity(2, 2);
  cone.b = Eigen::Vector2d(-2.0, 3.0);
  cone.g = Eigen::VectorXd::Zero(2);
  cone.h = 1.0;
  program.AddCone(cone);
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 3.0, kTol);
  EXPECT_NEAR(r.y(1), -3.0, kTol);
}

TEST(CsdpSolverTest, EqualitiesAreHonoured) {
  // SmallLp with x − 2y = 2: x = 2 + 2y, so y ≤ min(2/3, 0.8, 0.75) and the
  // objective 6 + 8y peaks at y = 2/3, x = 10/3, value 34/3.
  ConvexProgram program = SmallLp();
  program.AddEquality(Row({1, -2}), 2.0);
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 10.0 / 3.0, kTol);
  EXPECT_NEAR(r.y(1), 2.0 / 3.0, kTol);
  EXPECT_NEAR(r.objective, 34.0 / 3.0, kTol);
  EXPECT_NEAR(r.y(0) - 2.0 * r.y(1), 2.0, 1e-9);
}

TEST(CsdpSolverTest, RedundantConsistentEqualitiesGiveTheSameOptimum) {
  ConvexProgram program = SmallLp();
  program.AddEquality(Row({1, -2}), 2.0);
  program.AddEquality(Row({-2, 4}), -4.0);  // the same plane, scaled
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 10.0 / 3.0, kTol);
  EXPECT_NEAR(r.y(1), 2.0 / 3.0, kTol);
}

TEST(CsdpSolverTest, InconsistentEqualitiesAreInfeasible) {
  ConvexProgram program = SmallLp();
  program.AddEquality(Row({1, -2}), 2.0);
  program.AddEquality(Row({2, -4}), 5.0);  // parallel plane: no common point
  const SolveResult r = CsdpSolver().Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);
}

TEST(CsdpSolverTest, EqualitiesThatFixEveryVariableAreCheckedWithoutCsdp) {
  ConvexProgram feasible = SmallLp();
  feasible.AddEquality(Row({1, 0}), 1.0);
  feasible.AddEquality(Row({0, 1}), 1.0);
  const SolveResult r = CsdpSolver().Solve(feasible);
  ExpectSolvedFeasibly(feasible, r);
  EXPECT_NEAR(r.y(0), 1.0, 1e-12);
  EXPECT_NEAR(r.y(1), 1.0, 1e-12);

  ConvexProgram infeasible = SmallLp();
  infeasible.AddEquality(Row({1, 0}), 5.0);  // x = 5 > 3.5
  infeasible.AddEquality(Row({0, 1}), 0.0);
  EXPECT_EQ(CsdpSolver().Solve(infeasible).status, SolveStatus::kInfeasible);
}

TEST(CsdpSolverTest, EqualityConstrainedEigenvalueProblem) {
  // max t s.t. M − tI ⪰ 0 with an extra variable s, tied by s − t = 1 and
  // entering nothing else: t is still λ_min(M) and s = t + 1.
  std::mt19937 rng(11);
  const Eigen::MatrixXd m = RandomSymmetric(4, rng);
  ConvexProgram program(2);
  program.objective() << 1.0, 0.0;
  program.AddLmi(ShiftedBlock(m, 2, 0));
  program.AddEquality(Row({-1, 1}), 1.0);
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), MinEigenvalue(m), kTol);
  EXPECT_NEAR(r.y(1), r.y(0) + 1.0, 1e-9);
}

TEST(CsdpSolverTest, InfeasibleLmiIsReportedInfeasible) {
  // [[y, 1], [1, −y]] ⪰ 0 needs −y² − 1 ≥ 0: no y satisfies it.
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  LmiBlock block;
  block.constant = (Eigen::MatrixXd(2, 2) << 0, 1, 1, 0).finished();
  block.coefficients = {(Eigen::MatrixXd(2, 2) << 1, 0, 0, -1).finished()};
  program.AddLmi(block);
  const SolveResult r = CsdpSolver().Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
  EXPECT_EQ(r.solver_code, 2);  // CSDP's dual (our program) infeasible
  EXPECT_EQ(r.y.size(), 0);
}

TEST(CsdpSolverTest, UnboundedLmiIsReportedUnbounded) {
  // max y1 + y2 s.t. [[1 + y1, y2], [y2, 1 + y1]] ⪰ 0, i.e. |y2| ≤ 1 + y1.
  ConvexProgram program(2);
  program.objective() << 1.0, 1.0;
  LmiBlock block;
  block.constant = Eigen::MatrixXd::Identity(2, 2);
  block.coefficients = {Eigen::MatrixXd::Identity(2, 2),
                        (Eigen::MatrixXd(2, 2) << 0, 1, 1, 0).finished()};
  program.AddLmi(block);
  const SolveResult r = CsdpSolver().Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kUnbounded) << r.solver_message;
  EXPECT_EQ(r.solver_code, 1);  // CSDP's primal infeasible
  EXPECT_EQ(r.y.size(), 0);
}

TEST(CsdpSolverTest, InfeasibleLinearProgramIsReportedInfeasible) {
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  program.AddInequality(Row({1}), -1.0);   // y ≤ −1
  program.AddInequality(Row({-1}), -1.0);  // y ≥ 1
  EXPECT_EQ(CsdpSolver().Solve(program).status, SolveStatus::kInfeasible);
}

TEST(CsdpSolverTest, VariableInNoConstraintWithZeroObjectiveIsFixedAtZero) {
  ConvexProgram program(3);  // y1 appears nowhere and costs nothing
  program.objective() << 1.0, 0.0, -1.0;
  program.AddInequality(Row({1, 0, 0}), 2.0);
  program.AddInequality(Row({0, 0, -1}), 1.0);  // y2 ≥ −1
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 2.0, kTol);
  EXPECT_EQ(r.y(1), 0.0);
  EXPECT_NEAR(r.y(2), -1.0, kTol);
}

TEST(CsdpSolverTest, ProgramWithoutConstraintsOrObjectiveIsSolvedAtZero) {
  ConvexProgram program(2);
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_EQ(r.y, Eigen::VectorXd::Zero(2));
}

TEST(CsdpSolverTest, VariableInNoConstraintWithObjectiveIsUnbounded) {
  ConvexProgram program(2);
  program.objective() << 1.0, 0.5;  // y1 is free and improves the objective
  program.AddInequality(Row({1, 0}), 2.0);
  const SolveResult r = CsdpSolver().Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kUnbounded) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);

  ConvexProgram only_free(1);
  only_free.objective()(0) = -1.0;
  EXPECT_EQ(CsdpSolver().Solve(only_free).status, SolveStatus::kUnbounded);
}

TEST(CsdpSolverTest, FreeImprovingVariableDoesNotHideInfeasibility) {
  ConvexProgram program(2);
  program.objective() << 0.0, 1.0;
  program.AddInequality(Row({1, 0}), -1.0);
  program.AddInequality(Row({-1, 0}), -1.0);
  EXPECT_EQ(CsdpSolver().Solve(program).status, SolveStatus::kInfeasible);
}

TEST(CsdpSolverTest, ConcurrentSolvesMatchSequentialOnes) {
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
  CsdpSolver solver;
  std::vector<SolveResult> sequential;
  for (const auto& p : programs) sequential.push_back(solver.Solve(p));

  std::vector<SolveResult> concurrent(programs.size());
  auto work = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) concurrent[i] = solver.Solve(programs[i]);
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

TEST(CsdpSolverTest, SolvesWriteNothingToStdout) {
  std::mt19937 rng(3);
  const ConvexProgram optimal = MinEigenvalueProgram(RandomSymmetric(6, rng));
  CsdpOptions one_iteration;
  one_iteration.maxiter = 1;

  testing::internal::CaptureStdout();
  CsdpSolver().Solve(optimal);
  CsdpSolver().Solve(SmallLp());
  CsdpSolver(one_iteration).Solve(optimal);
  {
    ConvexProgram infeasible(1);
    infeasible.AddInequality(Row({1}), -1.0);
    infeasible.AddInequality(Row({-1}), -1.0);
    CsdpSolver().Solve(infeasible);
  }
  std::fflush(stdout);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(CsdpSolverTest, ParamFileInWorkingDirectoryIsIgnored) {
  // easy_sdp() would read param.csdp from the working directory; we must not.
  const auto old_dir = std::filesystem::current_path();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gig_csdp_param_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "param.csdp") << "maxiter=1\nprintlevel=3\n";
  }
  std::filesystem::current_path(dir);
  std::mt19937 rng(5);
  const Eigen::MatrixXd m = RandomSymmetric(5, rng);
  testing::internal::CaptureStdout();
  const SolveResult r = CsdpSolver().Solve(MinEigenvalueProgram(m));
  std::fflush(stdout);
  const std::string out = testing::internal::GetCapturedStdout();
  std::filesystem::current_path(old_dir);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(out, "");
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.y(0), MinEigenvalue(m), kTol);
  EXPECT_GT(r.iterations, 1);
}

TEST(CsdpSolverTest, OneIterationIsNeverReportedOptimalWithAWrongAnswer) {
  std::mt19937 rng(9);
  CsdpOptions options;
  options.maxiter = 1;
  CsdpSolver solver(options);
  for (int n : {3, 8}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const SolveResult r = solver.Solve(MinEigenvalueProgram(m));
    EXPECT_NE(r.status, SolveStatus::kOptimal) << r.solver_message;
    EXPECT_EQ(r.status, SolveStatus::kIterationLimit) << r.solver_message;
    EXPECT_EQ(r.solver_code, 4);
    EXPECT_EQ(r.iterations, 1);
    EXPECT_EQ(r.y.size(), 0);
  }
}

TEST(CsdpSolverTest, BlockOfSizeOne) {
  // [2 − y] ⪰ 0 and [y + 5] ⪰ 0: max y = 2, min y = −5.
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  LmiBlock upper{Eigen::MatrixXd::Constant(1, 1, 2.0), {Eigen::MatrixXd::Constant(1, 1, -1.0)}, "upper"};
  LmiBlock lower{Eigen::MatrixXd::Constant(1, 1, 5.0), {Eigen::MatrixXd::Constant(1, 1, 1.0)}, "lower"};
  program.AddLmi(upper);
  program.AddLmi(lower);
  SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), 2.0, kTol);

  program.objective()(0) = -1.0;
  r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), -5.0, kTol);
}

TEST(CsdpSolverTest, MixedBlocksOfDifferentSizesBindAtTheSmallestEigenvalue) {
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
  const SolveResult r = CsdpSolver().Solve(program);
  ExpectSolvedFeasibly(program, r);
  EXPECT_NEAR(r.y(0), expected, kTol);
  EXPECT_NEAR(r.y(1), 1.0, kTol);
}

TEST(CsdpSolverTest, InvalidOptionsAreRejected) {
  CsdpOptions options;
  options.maxiter = 0;
  EXPECT_THROW(CsdpSolver{options}, SolverError);
  options = {};
  options.axtol = -1.0;
  EXPECT_THROW(CsdpSolver{options}, SolverError);
  options = {};
  options.minstepfrac = 0.99;  // above maxstepfrac
  EXPECT_THROW(CsdpSolver{options}, SolverError);
}

}  // namespace
}  // namespace gig
