// The subspace solver (plugins/solvers/subspace) on the operator's program
// against the interior-point solvers on the whole program: the same α to
// 1e-6 on random instances of 60 to 150 robots (sparse and complete, both
// formulations, several attack blocks, jammed links and lost robots), and
// the returned move meets every constraint of the whole program to 1e-6.
// The blocks are restricted from 20 robots on, so every attack block is; with
// sparse checks too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gig/mas/operator_program.h"
#include "random_operator_instance.h"
#include "sdp_solvers.h"
#include "subspace_solver.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing_instances::Instance;
using testing_instances::RandomInstance;

std::vector<Instance> Instances() {
  std::vector<Instance> out;
  unsigned seed = 101;
  out.push_back(RandomInstance(seed++, 20, 40, 0.15, Formulation::kLinearized, false));  // sparse, 60
  out.push_back(RandomInstance(seed++, 10, 50, 1.0, Formulation::kLinearized, false));   // complete, 60
  out.push_back(RandomInstance(seed++, 30, 70, 0.08, Formulation::kLinearized, true));   // sparse, 100
  out.push_back(RandomInstance(seed++, 8, 52, 0.3, Formulation::kPaper, true));          // paper, 60
  out.push_back(RandomInstance(seed++, 50, 100, 0.05, Formulation::kLinearized, false)); // sparse, 150
  return out;
}

class SubspaceOperatorProgram : public ::testing::TestWithParam<std::string> {};

TEST_P(SubspaceOperatorProgram, SameAlphaAsTheWholeProgram) {
  auto whole = testing_solvers::MakeSdpSolver("csdp");
  SubspaceOptions options;
  options.min_block = 20;
  options.remember = false;
  // "small_blocks": the restricted programs by the small-block method, CSDP
  // behind it; "sparse_checks": the same with every block's eigenvalue checks
  // sparse where it splits into sparse plus γ11ᵀ (the complete instance's
  // blocks do not: they stay dense).
  options.small_blocks = GetParam() == "small_blocks" || GetParam() == "sparse_checks";
  if (GetParam() == "sparse_checks") options.sparse_checks_from = 20;
  const std::string inner = options.small_blocks ? "csdp" : GetParam();
  SubspaceSolver subspace(testing_solvers::MakeSdpSolver(inner), inner, options);
  double largest_gap = 0.0;
  int sparse_solves = 0;  // those with a sparse check in their final round
  for (const Instance& in : Instances()) {
    SCOPED_TRACE(in.name);
    const OperatorProgram built = BuildOperatorProgram(in.problem);
    const SolveResult want = whole->Solve(built.program);
    const SolveResult got = subspace.Solve(built.program);
    ASSERT_TRUE(IsUsable(want.status)) << want.solver_message;
    ASSERT_TRUE(IsUsable(got.status)) << got.solver_message;
    // Solved by subspaces, not handed back whole.
    EXPECT_EQ(got.solver_message.find("whole program"), std::string::npos) << got.solver_message;
    EXPECT_NEAR(got.y(0), want.y(0), 1e-6) << got.solver_message;
    EXPECT_LT(built.program.MaxViolation(got.y), 1e-6) << got.solver_message;
    largest_gap = std::max(largest_gap, std::abs(got.y(0) - want.y(0)));
    if (got.solver_message.find(" 0 sparse") == std::string::npos) ++sparse_solves;
  }
  // The three sparse linearised instances were checked sparse.
  if (GetParam() == "sparse_checks") EXPECT_GE(sparse_solves, 3);
  std::printf("max |Δα| subspace (%s) against csdp: %.3g\n", GetParam().c_str(), largest_gap);
}

INSTANTIATE_TEST_SUITE_P(InnerSolvers, SubspaceOperatorProgram,
                         ::testing::Values("csdp", "sdpa", "small_blocks", "sparse_checks"),
                         testing_solvers::SolverName());

// Scenario generation's pattern: the program of one state and player solved,
// then again with one attack more. The second solve starts from the first's
// subspace and gives the α of a fresh solver.
TEST(SubspaceOperatorProgram, ARememberedStartGivesTheSameAlpha) {
  Instance in = RandomInstance(211, 25, 55, 0.12, Formulation::kLinearized, false);
  SubspaceOptions options;
  options.min_block = 20;
  SubspaceSolver remembering(testing_solvers::MakeSdpSolver("sdpa"), "sdpa", options);
  options.remember = false;
  SubspaceSolver fresh(testing_solvers::MakeSdpSolver("sdpa"), "sdpa", options);

  OperatorProgramBuilder builder(in.problem);
  builder.AddAttack(in.problem.attacks.front());
  const SolveResult first = remembering.Solve(builder.built().program);
  ASSERT_TRUE(IsUsable(first.status)) << first.solver_message;
  builder.AddAttack({0});
  const SolveResult again = remembering.Solve(builder.built().program);
  const SolveResult want = fresh.Solve(builder.built().program);
  ASSERT_TRUE(IsUsable(again.status)) << again.solver_message;
  ASSERT_TRUE(IsUsable(want.status)) << want.solver_message;
  EXPECT_NEAR(again.y(0), want.y(0), 1e-6);
  EXPECT_LT(builder.built().program.MaxViolation(again.y), 1e-6);
}

}  // namespace
}  // namespace gig::mas
