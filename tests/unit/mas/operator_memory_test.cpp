// The operator's part of the memory plan (memory_plan.h): it describes its
// program's shape and counts what it keeps, not what a solver copies. The
// described shape is checked against the program the builder makes at the
// first scenario round (2 attack blocks), the counted distance rows against
// the rows it keeps, and the solver's plan for the same player is ordered by
// solver as measured (docs/performance.md, "Memory estimate").
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "../../../games/mas_connectivity/src/operator_player.h"
#include "csdp_solver.h"
#include "gig/mas/memory_plan.h"
#include "gig/mas/operator_program.h"
#include "gig/program_memory.h"
#include "random_operator_instance.h"
#include "sdpa_solver.h"
#include "subspace_solver.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing_instances::Instance;
using testing_instances::RandomInstance;

std::vector<Instance> Instances(bool damaged) {
  std::vector<Instance> out;
  unsigned seed = 11;
  for (Formulation f : {Formulation::kLinearized, Formulation::kPaper}) {
    out.push_back(RandomInstance(seed++, 3, 5, 1.0, f, damaged));      // complete, 8: every row
    out.push_back(RandomInstance(seed++, 6, 24, 1.0, f, damaged));     // complete, 30: every row
    out.push_back(RandomInstance(seed++, 8, 32, 0.2, f, damaged));     // 40: implied rows dropped
    out.push_back(RandomInstance(seed++, 30, 170, 0.03, f, damaged));  // 200, sparse
    out.push_back(RandomInstance(seed++, 40, 160, 0.03, f, damaged, 2.0));  // 200, crowded
  }
  return out;
}

// The program at the first scenario round: two attack blocks.
OperatorProgram FirstRound(Instance& in) {
  in.problem.attacks.resize(2);
  return BuildOperatorProgram(in.problem);
}

double Described(const Instance& in) {
  return CountDistanceRows(*in.model, in.problem.positions, in.problem.controlled, in.problem.max_move);
}

TEST(CountDistanceRows, IsTheNumberOfRowsTheProgramKeeps) {
  for (Instance& in : Instances(false)) {
    const OperatorProgram built = FirstRound(in);
    if (in.problem.formulation == Formulation::kLinearized)
      // Every kept pair's linearised distance moves with t (no two robots
      // share an (x, y)): the count is exact.
      EXPECT_EQ(Described(in), built.program.num_inequalities()) << in.name;
    else  // the EDM basis can leave a pair no move: fewer rows
      EXPECT_GE(Described(in), built.program.num_inequalities()) << in.name;
  }
}

TEST(CountDistanceRows, BoundsTheRowsOfADamagedNetwork) {
  for (Instance& in : Instances(true))
    EXPECT_GE(Described(in), FirstRound(in).program.num_inequalities()) << in.name;
}

TEST(OperatorProgramShape, DescribesTheProgramOfTheFirstScenarioRound) {
  for (bool damaged : {false, true})
    for (Instance& in : Instances(damaged)) {
      const OperatorProgram built = FirstRound(in);
      const ProgramShape actual = ShapeOf(built.program);
      const ProgramShape described =
          OperatorProgramShape(SizeOf(*in.model), static_cast<long>(in.problem.controlled.size()),
                               in.problem.formulation, Described(in));
      SCOPED_TRACE(in.name);
      if (in.problem.formulation == Formulation::kLinearized)
        EXPECT_EQ(described.variables, actual.variables);
      else
        EXPECT_GE(described.variables, actual.variables);
      // The attack blocks: as many, as large (a lost robot only shrinks them),
      // with at least as many entries.
      ASSERT_GE(described.lmis.size(), 1u);
      EXPECT_EQ(described.lmis[0].count, built.attack_blocks);
      for (const LmiShape& block : actual.lmis) {
        if (block.side <= 3.0 && in.problem.formulation == Formulation::kPaper) continue;  // EDM
        EXPECT_LE(block.side, described.lmis[0].side);
        EXPECT_LE(block.nonzeros, described.lmis[0].nonzeros);
      }
      EXPECT_EQ(described.LargestMatrixBlock() == actual.LargestMatrixBlock(), !damaged);
      double cones = 0.0;
      for (const ConeShape& c : actual.cones) cones += c.count;
      EXPECT_GE(described.cones.at(0).count, cones);
      EXPECT_GE(described.inequalities, actual.inequalities);
      EXPECT_GE(described.inequality_nonzeros, actual.inequality_nonzeros);
      EXPECT_GE(ProgramBytes(described), ProgramBytes(actual));
    }
}

constexpr double kDense1000 = 8.0 * 1000 * 1000;  // one 1000×1000 matrix of doubles

TEST(OperatorMemory, CountsWhatTheOperatorKeepsAndNoSolverCopies) {
  // 2 attack blocks and the builder's L(w) + γ11ᵀ: 3 dense matrices, with
  // their coefficients (401 sparse 1000×1000 matrices each, 4 KB of column
  // index apiece) and the cones' dense rows: under 6. The solver's copies (an
  // interior-point solver: over 10 per block) are the solver's to plan.
  const double kept =
      TotalBytes(OperatorMemory({1000, 6000.0}, 200, Formulation::kLinearized, 200.0));
  EXPECT_GE(kept, 3.0 * kDense1000);
  EXPECT_LT(kept, 6.0 * kDense1000);
}

TEST(ProgramWorkingMemory, TheSameOperatorPlansMoreInAnInteriorPointSolverThanInTheSubspaceSolver) {
  std::mt19937 rng(4);
  const auto model = testing::MakeRandomModel(rng, 200, 800, 0.006, 12.0);
  std::vector<int> controlled;
  for (int r = 0; r < 200; ++r) controlled.push_back(r);
  const OperatorPlayer player(model, controlled, 0.2, Formulation::kLinearized);
  const auto csdp = std::make_shared<CsdpSolver>();
  const auto sdpa = std::make_shared<SdpaSolver>();
  const SubspaceSolver subspace(sdpa, "sdpa", SubspaceOptions{});
  const double with_csdp = TotalBytes(ProgramWorkingMemory(player, *csdp));
  const double with_sdpa = TotalBytes(ProgramWorkingMemory(player, *sdpa));
  const double with_subspace = TotalBytes(ProgramWorkingMemory(player, subspace));
  // Measured per block of 1000: CSDP about 14 dense copies, SDPA 16; the
  // subspace solver one for its eigenvalue checks and small restricted programs.
  EXPECT_GT(with_csdp, 2.0 * 11.0 * kDense1000);
  EXPECT_GT(with_sdpa, with_csdp);
  EXPECT_GE(with_subspace, kDense1000);
  EXPECT_LT(with_subspace, with_csdp / 4.0);
}

}  // namespace
}  // namespace gig::mas
