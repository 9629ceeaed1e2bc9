// CSDP-specific behaviour of gig::CsdpSolver: its return codes on programs
// whose answer is known, parameter files ignored, options checked. What every
// SDP solver must do is tested in sdp_solver_test.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "csdp_solver.h"
#include "gig/error.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

constexpr double kTol = 1e-6;

TEST(CsdpSolverTest, ReturnCodesOfOptimalInfeasibleUnboundedAndIterationLimit) {
  std::mt19937 rng(7);
  EXPECT_EQ(CsdpSolver().Solve(MinEigenvalueProgram(RandomSymmetric(5, rng))).solver_code, 0);

  // CSDP's dual (our program) infeasible.
  EXPECT_EQ(CsdpSolver().Solve(InfeasibleLmiProgram()).solver_code, 2);

  // CSDP's primal infeasible (our program unbounded).
  EXPECT_EQ(CsdpSolver().Solve(UnboundedLmiProgram()).solver_code, 1);

  CsdpOptions one_iteration;
  one_iteration.maxiter = 1;
  EXPECT_EQ(CsdpSolver(one_iteration).Solve(MinEigenvalueProgram(RandomSymmetric(8, rng))).solver_code, 4);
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
