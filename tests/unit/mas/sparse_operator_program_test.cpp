// The sparse assembly of the operator's program (operator_program.h: the
// attack LMIs as L + γ 11ᵀ − α I, implied distance rows left out, attacks
// appended to a program built once) against the dense assembly it replaced
// (dense_operator_program.h: Vᵀ L V − α I over an orthonormal basis of 1⊥):
// the same λ₂ in every block at every feasible move, and the same optimal α,
// on random instances of 8 to 100 robots, complete and sparse, both formulations,
// with jammed links and lost robots.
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

std::vector<Instance> Instances() {
  std::vector<Instance> out;
  unsigned seed = 1;
  for (Formulation f : {Formulation::kLinearized, Formulation::kPaper})
    for (bool damaged : {false, true}) {
      out.push_back(RandomInstance(seed++, 3, 5, 1.0, f, damaged));    // complete, 8
      out.push_back(RandomInstance(seed++, 4, 12, 0.3, f, damaged));   // sparse, 16
      out.push_back(RandomInstance(seed++, 6, 24, 1.0, f, damaged));   // complete, 30
    }
  out.push_back(RandomInstance(seed++, 3, 57, 1.0, Formulation::kPaper, false));       // complete, 60
  out.push_back(RandomInstance(seed++, 6, 94, 0.06, Formulation::kLinearized, true));  // sparse, 100
  return out;
}

// λ_min of an LMI block at y (α's coefficient included).
double MinEigenvalueAt(const LmiBlock& block, const Eigen::VectorXd& y) {
  Eigen::MatrixXd m = block.constant;
  for (size_t i = 0; i < block.coefficients.size(); ++i) m += y(static_cast<Eigen::Index>(i)) * block.coefficients[i];
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

// A random t whose moves meet the move limits (‖δᵢ‖ ≤ dᵧ).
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

// With α = 0, the sparse and the dense attack blocks have the same smallest
// eigenvalue at every feasible move: λ₂ of the linearised Laplacian.
TEST(SparseOperatorProgram, AttackBlocksHaveTheDenseBlocksLambda2AtFeasibleMoves) {
  for (const Instance& in : Instances()) {
    SCOPED_TRACE(in.name);
    const OperatorProgram sparse = BuildOperatorProgram(in.problem);
    const OperatorProgram dense = reference::BuildDenseOperatorProgram(in.problem);
    ASSERT_EQ(sparse.attack_blocks, dense.attack_blocks);
    ASSERT_EQ(sparse.basis.cols(), dense.basis.cols());
    std::mt19937 rng(7);
    for (int sample = 0; sample < 2; ++sample) {
      Eigen::VectorXd y = Eigen::VectorXd::Zero(sparse.program.num_variables());
      if (sample > 0) y.tail(sparse.basis.cols()) = RandomFeasibleMove(sparse, in.problem.max_move, rng);
      for (int b = 0; b < sparse.attack_blocks; ++b) {
        // The dense program lists its attack blocks first, the sparse one
        // after the EDM block (paper formulation).
        const int offset = static_cast<int>(sparse.program.lmis().size()) - sparse.attack_blocks;
        const double got = MinEigenvalueAt(sparse.program.lmis()[offset + b], y);
        const double want = MinEigenvalueAt(dense.program.lmis()[b], y);
        EXPECT_NEAR(got, want, 1e-9 * (1.0 + std::abs(want))) << "block " << b << ", sample " << sample;
      }
    }
  }
}

class SparseOperatorProgramSolved : public ::testing::TestWithParam<std::string> {};

// The optimal α of the sparse program is the dense program's to 1e-6.
TEST_P(SparseOperatorProgramSolved, SameAlphaAsTheDenseFormulation) {
  auto solver = testing_solvers::MakeSdpSolver(GetParam());
  double largest_gap = 0.0;
  for (const Instance& in : Instances()) {
    SCOPED_TRACE(in.name);
    const OperatorProgram sparse = BuildOperatorProgram(in.problem);
    const OperatorProgram dense = reference::BuildDenseOperatorProgram(in.problem);
    const SolveResult a = solver->Solve(sparse.program);
    const SolveResult b = solver->Solve(dense.program);
    ASSERT_EQ(a.status, SolveStatus::kOptimal) << a.solver_message;
    ASSERT_EQ(b.status, SolveStatus::kOptimal) << b.solver_message;
    EXPECT_NEAR(a.y(0), b.y(0), 1e-6);
    largest_gap = std::max(largest_gap, std::abs(a.y(0) - b.y(0)));
    // Every row the sparse program left out holds at its optimum.
    EXPECT_LT(dense.program.MaxViolation(a.y), 1e-6);
  }
  RecordProperty("max_alpha_gap", std::to_string(largest_gap));
  std::printf("max |Δα| over the instances (%s): %.3g\n", GetParam().c_str(), largest_gap);
}

INSTANTIATE_TEST_SUITE_P(Solvers, SparseOperatorProgramSolved,
                         ::testing::ValuesIn(testing_solvers::SdpSolverNames()),
                         testing_solvers::SolverName());

// The largest g·t over the move limits ‖δ_q‖ ≤ d when t stacks the δ_q
// (formulation linearized: the basis is the identity): d Σ_q ‖(g_2q, g_2q+1)‖.
double LargestOverMoveLimits(const SparseRowMatrix& g, int row, double d) {
  Eigen::VectorXd dense = Eigen::VectorXd::Zero(g.cols());
  for (SparseRowMatrix::InnerIterator it(g, row); it; ++it) dense(it.col()) = it.value();
  double largest = 0.0;
  for (Eigen::Index q = 1; q + 1 < dense.size(); q += 2) largest += d * dense.segment<2>(q).norm();
  return largest;
}

bool HasRow(const SparseRowMatrix& g, const Eigen::VectorXd& h, const SparseRowMatrix& other_g,
            double other_h, int other_row) {
  const Eigen::RowVectorXd want = Eigen::RowVectorXd(other_g.row(other_row));
  for (int r = 0; r < g.rows(); ++r)
    if (std::abs(h(r) - other_h) <= 1e-12 * (1.0 + std::abs(other_h)) &&
        (Eigen::RowVectorXd(g.row(r)) - want).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + want.cwiseAbs().maxCoeff()))
      return true;
  return false;
}

// Every minimum-distance row of the dense program that some move within the
// limits could violate (its exact largest change, the support function of the
// move limits, exceeds its slack) is in the sparse program; the sparse program
// drops rows only in networks above kKeepEveryRowUpTo robots, and there it
// does drop some.
TEST(SparseOperatorProgram, RowsLeftOutAreImpliedByTheMoveLimits) {
  int checked_large = 0, binding = 0;
  std::vector<Instance> instances = Instances();
  // Crowded: many pairs near their minimum distance, so that some rows bind
  // and others are implied.
  for (unsigned seed : {71u, 72u}) {
    Instance in = RandomInstance(seed, 8, 40, 0.2, Formulation::kLinearized, seed == 72u, 1.6);
    in.problem.max_move = 0.3;
    instances.push_back(std::move(in));
  }
  for (const Instance& in : instances) {
    if (in.problem.formulation != Formulation::kLinearized) continue;
    SCOPED_TRACE(in.name);
    const OperatorProgram sparse = BuildOperatorProgram(in.problem);
    const OperatorProgram dense = reference::BuildDenseOperatorProgram(in.problem);
    const SparseRowMatrix gs = sparse.program.inequality_matrix(), gd = dense.program.inequality_matrix();
    const Eigen::VectorXd hs = sparse.program.inequality_rhs(), hd = dense.program.inequality_rhs();
    const int robots = in.problem.alive.empty() ? in.model->num_robots() : static_cast<int>(in.problem.alive.size());
    if (robots <= kKeepEveryRowUpTo) {
      EXPECT_EQ(gs.rows(), gd.rows());
      continue;
    }
    ++checked_large;
    EXPECT_LT(gs.rows(), gd.rows());
    for (int r = 0; r < gd.rows(); ++r)
      if (LargestOverMoveLimits(gd, r, in.problem.max_move) > hd(r)) {
        ++binding;
        EXPECT_TRUE(HasRow(gs, hs, gd, hd(r), r)) << "a row that a move could violate is missing: " << r;
      }
  }
  EXPECT_GT(checked_large, 0);
  EXPECT_GT(binding, 0);  // else the instances test nothing
}

// Adding the attacks one at a time to one builder gives the program built
// with all of them at once.
TEST(SparseOperatorProgram, AttacksAppendedToABuilderMatchABuildWithAllOfThem) {
  const Instance in = RandomInstance(40, 4, 12, 0.5, Formulation::kPaper, true);
  OperatorProgramBuilder builder(in.problem);
  for (const auto& attack : in.problem.attacks) builder.AddAttack(attack);
  const OperatorProgram all = BuildOperatorProgram(in.problem);
  ASSERT_EQ(builder.built().program.lmis().size(), all.program.lmis().size());
  for (size_t b = 0; b < all.program.lmis().size(); ++b) {
    const LmiBlock& x = builder.built().program.lmis()[b];
    const LmiBlock& y = all.program.lmis()[b];
    EXPECT_EQ((x.constant - y.constant).cwiseAbs().maxCoeff(), 0.0);
    for (size_t i = 0; i < x.coefficients.size(); ++i)
      EXPECT_EQ(Eigen::MatrixXd(x.coefficients[i] - y.coefficients[i]).cwiseAbs().maxCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace gig::mas
