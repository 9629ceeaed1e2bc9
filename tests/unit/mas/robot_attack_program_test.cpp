// The operator's program with anticipated robot attacks (AnticipatedAttack
// with robots: the attack LMI over the robots that remain, its own γ) against
// the dense reference, which builds such a block its own way (Vₑᵀ Lₑ Vₑ − α I
// with Vₑ an orthonormal basis of 1⊥ over the robots that remain, the links
// among them taken from the model anew): the same λ₂ in every block at
// feasible moves and the same optimal α, on random instances of 8 to 30
// robots (both formulations, with jammed links and lost robots); a removed
// robot's moves are absent from its block; an attack leaving one robot is α ≤ 0.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <string>

#include "dense_operator_program.h"
#include "gig/mas/operator_program.h"
#include "random_operator_instance.h"
#include "sdp_solvers.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing_instances::Instance;
using testing_instances::RandomInstance;

// `in` with robot attacks added: a controlled robot, one or two others (with
// a link cut beside), and, when one is lost already, that one too.
Instance WithRobotAttacks(Instance in, unsigned seed) {
  std::mt19937 rng(seed);
  const int n = in.model->num_robots();
  std::uniform_int_distribution<int> any_robot(0, n - 1);
  OperatorProblem& pb = in.problem;
  pb.attacks.push_back(AnticipatedAttack({}, {pb.controlled.front()}));
  pb.attacks.push_back(AnticipatedAttack({}, {any_robot(rng), any_robot(rng)}));
  pb.attacks.push_back(AnticipatedAttack(pb.attacks.front().links, {any_robot(rng)}));
  for (int r = 0; r < n; ++r)
    if (!pb.alive.empty() && std::find(pb.alive.begin(), pb.alive.end(), r) == pb.alive.end())
      pb.attacks.push_back(AnticipatedAttack({}, {r, pb.controlled.back()}));
  in.name += ", robot attacks";
  return in;
}

std::vector<Instance> Instances() {
  std::vector<Instance> out;
  unsigned seed = 101;
  for (Formulation f : {Formulation::kLinearized, Formulation::kPaper})
    for (bool damaged : {false, true}) {
      out.push_back(WithRobotAttacks(RandomInstance(seed, 3, 5, 1.0, f, damaged), seed));
      ++seed;
      out.push_back(WithRobotAttacks(RandomInstance(seed, 4, 12, 0.3, f, damaged), seed));
      ++seed;
      out.push_back(WithRobotAttacks(RandomInstance(seed, 6, 24, 1.0, f, damaged), seed));
      ++seed;
    }
  return out;
}

double MinEigenvalueAt(const LmiBlock& block, const Eigen::VectorXd& y) {
  Eigen::MatrixXd m = block.constant;
  for (size_t i = 0; i < block.coefficients.size(); ++i)
    m += y(static_cast<Eigen::Index>(i)) * block.coefficients[i];
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

Eigen::VectorXd RandomFeasibleMove(const OperatorProgram& built, double max_move, std::mt19937& rng) {
  std::normal_distribution<double> gauss;
  const int p = static_cast<int>(built.basis.cols());
  Eigen::VectorXd t(p);
  for (int k = 0; k < p; ++k) t(k) = gauss(rng);
  const Eigen::VectorXd delta = built.basis * t;
  double worst = 0.0;
  for (Eigen::Index q = 0; q + 1 < delta.size(); q += 2) worst = std::max(worst, delta.segment<2>(q).norm());
  return worst > 0.0 ? Eigen::VectorXd(t * (max_move / worst)) : t;
}

TEST(RobotAttackProgram, BlocksHaveTheDenseReferencesLambda2AtFeasibleMoves) {
  for (const Instance& in : Instances()) {
    SCOPED_TRACE(in.name);
    const OperatorProgram sparse = BuildOperatorProgram(in.problem);
    const OperatorProgram dense = reference::BuildDenseOperatorProgram(in.problem);
    ASSERT_EQ(sparse.attack_blocks, dense.attack_blocks);
    ASSERT_EQ(sparse.attack_blocks, static_cast<int>(in.problem.attacks.size()));
    std::mt19937 rng(7);
    for (int sample = 0; sample < 3; ++sample) {
      Eigen::VectorXd y = Eigen::VectorXd::Zero(sparse.program.num_variables());
      if (sample > 0) y.tail(sparse.basis.cols()) = RandomFeasibleMove(sparse, in.problem.max_move, rng);
      const int offset = static_cast<int>(sparse.program.lmis().size()) - sparse.attack_blocks;
      for (int b = 0; b < sparse.attack_blocks; ++b) {
        const double got = MinEigenvalueAt(sparse.program.lmis()[offset + b], y);
        const double want = MinEigenvalueAt(dense.program.lmis()[b], y);
        EXPECT_NEAR(got, want, 1e-9 * (1.0 + std::abs(want))) << "block " << b << ", sample " << sample;
      }
    }
  }
}

class RobotAttackProgramSolved : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotAttackProgramSolved, SameAlphaAsTheDenseReference) {
  auto solver = testing_solvers::MakeSdpSolver(GetParam());
  double largest_gap = 0.0;
  for (const Instance& in : Instances()) {
    SCOPED_TRACE(in.name);
    const SolveResult a = solver->Solve(BuildOperatorProgram(in.problem).program);
    const SolveResult b = solver->Solve(reference::BuildDenseOperatorProgram(in.problem).program);
    ASSERT_EQ(a.status, SolveStatus::kOptimal) << a.solver_message;
    ASSERT_EQ(b.status, SolveStatus::kOptimal) << b.solver_message;
    EXPECT_NEAR(a.y(0), b.y(0), 1e-6);
    largest_gap = std::max(largest_gap, std::abs(a.y(0) - b.y(0)));
  }
  std::printf("robot attacks: max |Δα| sparse against dense (%s): %.3g\n", GetParam().c_str(),
              largest_gap);
}

INSTANTIATE_TEST_SUITE_P(Solvers, RobotAttackProgramSolved,
                         ::testing::ValuesIn(testing_solvers::SdpSolverNames()),
                         testing_solvers::SolverName());

// With `linearized` (t = the (x, y) moves), the block of an attack removing a
// controlled robot has no entry in that robot's two variables, and every
// other block has.
TEST(RobotAttackProgram, ARemovedRobotsMoveIsAbsentFromItsBlockOnly) {
  Instance in = RandomInstance(7, 3, 5, 1.0, Formulation::kLinearized, false);
  const int q = 1;  // controlled[1]
  in.problem.attacks = {AnticipatedAttack({}, {in.problem.controlled[q]}), AnticipatedAttack({0})};
  const OperatorProgram built = BuildOperatorProgram(in.problem);
  ASSERT_EQ(built.attack_blocks, 2);
  const auto& lmis = built.program.lmis();
  const LmiBlock& without = lmis[lmis.size() - 2];
  const LmiBlock& with = lmis.back();
  EXPECT_EQ(without.constant.rows(), in.model->num_robots() - 1);
  EXPECT_EQ(with.constant.rows(), in.model->num_robots());
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_EQ(without.coefficients[1 + 2 * q + axis].nonZeros(), 0);
    EXPECT_GT(with.coefficients[1 + 2 * q + axis].nonZeros(), 0);
  }
}

// Removing all robots but one leaves no network: λ₂ = 0, so α ≤ 0.
TEST(RobotAttackProgram, AnAttackLeavingOneRobotBoundsAlphaByZero) {
  Instance in = RandomInstance(9, 3, 5, 1.0, Formulation::kLinearized, false);
  std::vector<int> all_but_one;
  for (int r = 1; r < in.model->num_robots(); ++r) all_but_one.push_back(r);
  in.problem.attacks = {AnticipatedAttack({}, all_but_one)};
  const OperatorProgram built = BuildOperatorProgram(in.problem);
  EXPECT_EQ(built.attack_blocks, 1);
  auto solver = testing_solvers::MakeSdpSolver("csdp");
  const SolveResult s = solver->Solve(built.program);
  ASSERT_EQ(s.status, SolveStatus::kOptimal) << s.solver_message;
  EXPECT_NEAR(s.y(0), 0.0, 1e-6);
}

}  // namespace
}  // namespace gig::mas
