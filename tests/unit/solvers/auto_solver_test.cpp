// The solver plugin "auto" (plugins/solvers/auto), loaded with csdp and sdpa
// through the registry as `gig run` does: it hands each program to the
// solver its largest matrix block calls for, returns that solver's answer
// (checked against the solver run directly) and says which one it used.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "csdp_solver.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "sdpa_solver.h"
#include "size_switch_solver.h"
#include "solver_from_yaml.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing_solvers::Plugins;
using testing_solvers::SolverFromYaml;

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

TEST(AutoSolverTest, LargestMatrixBlockCountsLmisAndConeArrows) {
  ConvexProgram program(3);
  EXPECT_EQ(LargestMatrixBlock(program), 0);
  program.AddInequality(Row({1, 0, 0}), 1.0);  // diagonal: not a matrix block
  EXPECT_EQ(LargestMatrixBlock(program), 0);
  std::mt19937 rng(1);
  program.AddLmi(ShiftedBlock(RandomSymmetric(4, rng), 3, 0));
  EXPECT_EQ(LargestMatrixBlock(program), 4);
  SecondOrderCone cone;  // ‖y‖ ≤ 1: an arrow block of side 3 + 1
  cone.a = Eigen::MatrixXd::Identity(3, 3);
  cone.b = Eigen::VectorXd::Zero(3);
  cone.g = Eigen::VectorXd::Zero(3);
  cone.h = 1.0;
  program.AddCone(cone);
  EXPECT_EQ(LargestMatrixBlock(program), 4);
  cone.a = Eigen::MatrixXd::Identity(3, 3).replicate(2, 1);
  cone.b = Eigen::VectorXd::Zero(6);
  program.AddCone(cone);
  EXPECT_EQ(LargestMatrixBlock(program), 7);
}

TEST(AutoSolverTest, PicksBySizeAndReturnsThatSolversAnswer) {
  auto solver = SolverFromYaml("solver: {plugin: auto, threshold: 6}");
  std::mt19937 rng(3);
  for (int n : {3, 5, 6, 9}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const ConvexProgram program = MinEigenvalueProgram(m);
    const SolveResult r = AsConic(*solver).Solve(program);
    ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
    const bool large = n >= 6;
    EXPECT_TRUE(StartsWith(r.solver_message, large ? "auto: sdpa" : "auto: csdp")) << r.solver_message;
    const SolveResult direct = large ? SdpaSolver().Solve(program) : CsdpSolver().Solve(program);
    // The same solver on the same program. (Not the iteration count: this
    // executable also links CSDP's adapter, whose iteration hook then
    // shadows the plugin's.)
    EXPECT_EQ(r.y, direct.y);
    EXPECT_NEAR(r.y(0), MinEigenvalue(m), 1e-6);
  }
}

TEST(AutoSolverTest, SolversAreConfigurable) {
  // Swapped roles and a solver option passed through: csdp with one
  // iteration for the large programs.
  auto solver = SolverFromYaml(
      "solver: {plugin: auto, threshold: 4, small: {plugin: sdpa}, large: {plugin: csdp, maxiter: 1}}");
  std::mt19937 rng(5);
  const SolveResult small = AsConic(*solver).Solve(MinEigenvalueProgram(RandomSymmetric(3, rng)));
  EXPECT_TRUE(StartsWith(small.solver_message, "auto: sdpa")) << small.solver_message;
  EXPECT_EQ(small.status, SolveStatus::kOptimal);
  const SolveResult large = AsConic(*solver).Solve(MinEigenvalueProgram(RandomSymmetric(5, rng)));
  EXPECT_TRUE(StartsWith(large.solver_message, "auto: csdp")) << large.solver_message;
  EXPECT_EQ(large.status, SolveStatus::kIterationLimit) << large.solver_message;
}

// The third tier: from `subspace_from` on, the subspace solver (with its own
// min_block, so that it restricts these small blocks too).
TEST(AutoSolverTest, HugeProgramsGoToTheSubspaceSolver) {
  auto solver = SolverFromYaml(
      "solver: {plugin: auto, threshold: 4, subspace_from: 12, huge: {plugin: subspace, min_block: 12}}");
  std::mt19937 rng(6);
  for (int n : {3, 8, 12, 30}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const SolveResult r = AsConic(*solver).Solve(MinEigenvalueProgram(m));
    ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
    const char* want = n >= 12 ? "auto: subspace (largest block " : n >= 4 ? "auto: sdpa" : "auto: csdp";
    EXPECT_TRUE(StartsWith(r.solver_message, want)) << r.solver_message;
    if (n >= 12) EXPECT_NE(r.solver_message.find("): subspace: "), std::string::npos) << r.solver_message;
    EXPECT_NEAR(r.y(0), MinEigenvalue(m), 1e-6) << r.solver_message;
  }
  EXPECT_THROW(SolverFromYaml("solver: {plugin: auto, threshold: 20, subspace_from: 20}"), ConfigError);
}

TEST(AutoSolverTest, BadSectionsAreConfigErrors) {
  EXPECT_THROW(SolverFromYaml("solver: {plugin: auto, threshold: 0}"), ConfigError);
  EXPECT_THROW(SolverFromYaml("solver: {plugin: auto, small: {plugin: nosuch}}"), ConfigError);
  EXPECT_THROW(SolverFromYaml("solver: {plugin: auto, large: {plugin: sdpa, maxIteration: 0}}"),
               ConfigError);
  try {
    SolverFromYaml("solver: {plugin: auto, small: {plugin: auto}}");
    ADD_FAILURE() << "auto inside auto was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.small"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
  }
}

}  // namespace
}  // namespace gig
