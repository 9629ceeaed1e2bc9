// The description of a program's shape and the solver's plan for it
// (gig/program_memory.h): shapes counted from programs built by hand, the
// engine's query passing a player's shape to its solver, and the storage a
// ConvexProgram of a shape holds.
#include "gig/program_memory.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCore>

namespace gig {
namespace GIG_TEST_LOCAL {

// max y0 s.t. a 4×4 LMI with 2 entries in y0 and 3 in y1, a 1×1 LMI, a cone
// of 2 rows, 3 inequalities with 4 entries, 1 equality with 2.
ConvexProgram HandBuilt() {
  ConvexProgram p(2);
  p.objective()(0) = 1.0;
  LmiBlock big;
  big.constant = Eigen::MatrixXd::Identity(4, 4);
  big.coefficients.assign(2, SparseMatrix(4, 4));
  big.coefficients[0].insert(0, 0) = -1.0;
  big.coefficients[0].insert(3, 3) = -1.0;
  big.coefficients[1].insert(1, 2) = 0.5;
  big.coefficients[1].insert(2, 1) = 0.5;
  big.coefficients[1].insert(2, 2) = 1.0;
  p.AddLmi(big);
  LmiBlock small;
  small.constant = Eigen::MatrixXd::Identity(1, 1);
  small.coefficients.assign(2, SparseMatrix(1, 1));
  small.coefficients[1].insert(0, 0) = 1.0;
  p.AddLmi(small);
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Zero(2, 2);
  cone.a(0, 1) = 1.0;
  cone.b = Eigen::VectorXd::Zero(2);
  cone.g = Eigen::VectorXd::Zero(2);
  cone.g(0) = 1.0;
  cone.h = 1.0;
  p.AddCone(cone);
  p.AddInequality(ConvexProgram::Terms{{0, 1.0}, {1, 1.0}}, 1.0);
  p.AddInequality(ConvexProgram::Terms{{0, 1.0}}, 2.0);
  p.AddInequality(ConvexProgram::Terms{{1, -1.0}}, 3.0);
  p.AddEquality(ConvexProgram::Terms{{0, 1.0}, {1, -1.0}}, 0.0);
  return p;
}

TEST(ShapeOf, CountsBlocksConesAndRowsOfAProgram) {
  const ProgramShape s = ShapeOf(HandBuilt());
  EXPECT_EQ(s.variables, 2.0);
  ASSERT_EQ(s.lmis.size(), 2u);
  EXPECT_EQ(s.lmis[0].side, 4.0);
  EXPECT_EQ(s.lmis[0].nonzeros, 5.0);
  EXPECT_EQ(s.lmis[0].count, 1.0);
  EXPECT_EQ(s.lmis[1].side, 1.0);
  EXPECT_EQ(s.lmis[1].nonzeros, 1.0);
  ASSERT_EQ(s.cones.size(), 1u);
  EXPECT_EQ(s.cones[0].rows, 2.0);
  EXPECT_EQ(s.cones[0].nonzeros, 1.0);
  EXPECT_EQ(s.cones[0].g_nonzeros, 1.0);
  EXPECT_EQ(s.inequalities, 3.0);
  EXPECT_EQ(s.inequality_nonzeros, 4.0);
  EXPECT_EQ(s.equalities, 1.0);
  EXPECT_EQ(s.equality_nonzeros, 2.0);
  // The 4×4 LMI against the cone's arrow block of side 3.
  EXPECT_EQ(s.LargestMatrixBlock(), 4.0);
}

TEST(ProgramShape, TheLargestMatrixBlockSkipsScalarLmisAndCountsAConeAsItsArrow) {
  ProgramShape s;
  s.lmis.push_back({1.0, 3.0, 50.0});   // scalar LMIs are diagonal entries
  s.cones.push_back({6.0, 6.0, 0.0, 2.0});  // arrow blocks of side 7
  EXPECT_EQ(s.LargestMatrixBlock(), 7.0);
  s.lmis.push_back({9.0, 3.0, 0.0});  // none of them
  EXPECT_EQ(s.LargestMatrixBlock(), 7.0);
  EXPECT_EQ(ProgramShape{}.LargestMatrixBlock(), 0.0);
}

TEST(ProgramBytes, HoldsAtLeastTheConstantsEntriesAndConesOfTheProgram) {
  const ConvexProgram p = HandBuilt();
  // Counted from the program itself: dense constants, coefficient entries
  // (value and index), each cone's dense A and g.
  double floor = 0.0;
  for (const LmiBlock& b : p.lmis()) {
    floor += 8.0 * static_cast<double>(b.constant.size());
    for (const SparseMatrix& f : b.coefficients) floor += 12.0 * static_cast<double>(f.nonZeros());
  }
  for (const SecondOrderCone& c : p.cones()) floor += 8.0 * static_cast<double>(c.a.size() + c.g.size());
  EXPECT_GE(ProgramBytes(ShapeOf(p)), floor);
  // Quadratic in a block's side: the dense constant.
  ProgramShape one{1.0, {{1000.0, 0.0, 1.0}}};
  ProgramShape two{1.0, {{2000.0, 0.0, 1.0}}};
  EXPECT_GE(ProgramBytes(one), 8.0 * 1000 * 1000);
  EXPECT_NEAR(ProgramBytes(two) / ProgramBytes(one), 4.0, 0.01);
}

// A player that describes a program, and a solver that plans `per_side`
// bytes per row of its largest block.
class DescribedPlayer : public Player, public ProgramShapeEstimate {
 public:
  explicit DescribedPlayer(double side) : side_(side) {}
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&, Solver&) override {
    return {};
  }
  ProgramShape LargestProgram() const override { return {3.0, {{side_, 0.0, 2.0}}}; }

 private:
  double side_;
};

class SilentPlayer : public Player {
 public:
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&, Solver&) override {
    return {};
  }
};

class PlanningSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  SolveResult Solve(const ConvexProgram&) override { return {}; }
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override {
    return {{100.0 * shape.LargestMatrixBlock() * shape.lmis[0].count, "for the test", true}};
  }
};

class SilentSolver : public ConicSolver {
 public:
  SolveResult Solve(const ConvexProgram&) override { return {}; }
};

TEST(ProgramWorkingMemory, HandsThePlayersShapeToItsSolver) {
  const PlanningSolver planning;
  const MemoryPlan plan = ProgramWorkingMemory(DescribedPlayer(40.0), planning);
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan[0].bytes, 100.0 * 40.0 * 2.0);
  EXPECT_TRUE(plan[0].transient);
  EXPECT_EQ(TotalBytes(SolverWorkingMemory(planning, {1.0, {{7.0, 0.0, 1.0}}})), 700.0);
}

TEST(ProgramWorkingMemory, IsEmptyWhenThePlayerOrTheSolverSaysNothing) {
  const PlanningSolver planning;
  const SilentSolver silent;
  EXPECT_TRUE(ProgramWorkingMemory(SilentPlayer(), planning).empty());
  EXPECT_TRUE(ProgramWorkingMemory(DescribedPlayer(40.0), silent).empty());
}

}  // namespace
}  // namespace gig
