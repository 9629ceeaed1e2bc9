// The subspace solver's rounds (plugins/solvers/subspace/small_block_rounds.h,
// SmallBlockRounds): a round whose form is updated in place gives, bit for
// bit, what the small-block method gives on that round's whole program; and
// where an update could differ from the block form (a variable that only the
// changing block entered and no longer enters, a changing block of side 1,
// equalities), the round is solved from its whole program.
#include <gtest/gtest.h>

#include <random>

#include "restricted_program.h"
#include "small_block_ipm.h"
#include "small_block_rounds.h"
#include "test_programs.h"

namespace gig {
namespace {

// max t  s.t.  B0 + Σᵢ xᵢBᵢ − tI ⪰ 0 (side n, the block that is restricted),
// ‖(x₂ⱼ₋₁, x₂ⱼ)‖ ≤ rⱼ, a few rows, and a small whole LMI in x₁, x₂. The
// last variable enters the large block through e₀e₀ᵀ − e₁e₁ᵀ, and with
// `bounded_last` two rows |x| ≤ 0.5 too.
ConvexProgram LargeBlockProgram(unsigned seed, int n, int pairs, bool bounded_last = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int nv = 2 + 2 * pairs;
  ConvexProgram program(nv);
  program.objective()(0) = 1.0;
  const Eigen::MatrixXd b0 = RandomPositiveDefinite(n, rng);
  std::vector<Eigen::MatrixXd> coefficients(nv);
  coefficients[0] = -Eigen::MatrixXd::Identity(n, n);
  for (int i = 1; i < nv - 1; ++i) coefficients[i] = 0.3 * RandomSymmetric(n, rng);
  coefficients[nv - 1] = Eigen::MatrixXd::Zero(n, n);
  coefficients[nv - 1](0, 0) = 1.0;   // bounded both ways by the block
  coefficients[nv - 1](1, 1) = -1.0;
  program.AddLmi(LmiBlock::FromDense(b0, coefficients, "large"));
  std::vector<Eigen::MatrixXd> small(nv, Eigen::MatrixXd::Zero(2, 2));
  small[1] = 0.5 * RandomSymmetric(2, rng);
  small[2] = 0.5 * RandomSymmetric(2, rng);
  program.AddLmi(LmiBlock::FromDense(Eigen::MatrixXd::Identity(2, 2), small, "small"));
  AddPairCones(program, pairs, rng, unit);
  if (bounded_last) {
    program.AddInequality(ConvexProgram::Terms{{nv - 1, 1.0}}, 0.5);
    program.AddInequality(ConvexProgram::Terms{{nv - 1, -1.0}}, 0.5);
  }
  for (int r = 0; r < 4; ++r)
    program.AddInequality(ConvexProgram::Terms{{1 + r, unit(rng)}, {2 + r, unit(rng)}}, 0.3);
  return program;
}

// An orthonormal n × k basis; with `skip_first` its first two rows are
// zero, so that the restriction of e₀e₀ᵀ − e₁e₁ᵀ vanishes.
Eigen::MatrixXd Basis(int n, int k, unsigned seed, bool skip_first) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, k);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) a(i, j) = (skip_first && i < 2) ? 0.0 : g(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, k);
  if (skip_first) q.topRows(2).setZero();  // exactly: Householder leaves round-off there
  return q;
}

void ExpectBitForBit(const SolveResult& rounds, const SolveResult& whole) {
  ASSERT_EQ(rounds.status, whole.status) << rounds.solver_message;
  EXPECT_EQ(rounds.iterations, whole.iterations);
  ASSERT_EQ(rounds.y.size(), whole.y.size());
  for (Eigen::Index i = 0; i < whole.y.size(); ++i) EXPECT_EQ(rounds.y(i), whole.y(i)) << "y(" << i << ")";
  EXPECT_EQ(rounds.objective, whole.objective);
  EXPECT_EQ(rounds.dual_objective, whole.dual_objective);
  EXPECT_EQ(rounds.solver_message, whole.solver_message);
}

struct Round {
  int k;
  bool skip_first;
};

// Solves `program` restricted to the rounds' bases both ways; returns how
// many rounds were updated in place.
int CompareRounds(const ConvexProgram& program, const std::vector<Round>& plan) {
  sdp::SmallBlockRounds rounds({0});
  const int n = static_cast<int>(program.lmis()[0].constant.rows());
  unsigned seed = 11;
  for (const Round& round : plan) {
    std::vector<Eigen::MatrixXd> bases(program.lmis().size());
    bases[0] = Basis(n, round.k, seed++, round.skip_first);
    const std::vector<LmiBlock> blocks{sdp::RestrictedBlock(program.lmis()[0], bases[0], std::nullopt)};
    const auto whole = [&] { return sdp::WithRestrictedBlocks(program, bases, blocks); };
    const SolveResult from_rounds = rounds.Solve(blocks, whole);
    const SolveResult from_whole = sdp::SolveSmallBlocks(whole());
    ExpectBitForBit(from_rounds, from_whole);
    EXPECT_TRUE(IsUsable(from_whole.status)) << "k " << round.k << ": " << from_whole.solver_message;
  }
  return rounds.updated_rounds();
}

TEST(SmallBlockRounds, EachRoundIsTheWholeProgramsSolveBitForBit) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const ConvexProgram program = LargeBlockProgram(seed, 30, 12);
    EXPECT_EQ(CompareRounds(program, {{4, false}, {7, false}, {9, false}, {14, false}}), 3);
  }
}

TEST(SmallBlockRounds, FallsBackWhenAVariableEntersNoBlockAnyMore) {
  // The last variable enters only the large block; in round 3 its
  // restriction is 0, and the block form drops it.
  const ConvexProgram program = LargeBlockProgram(4, 24, 6, /*bounded_last=*/false);
  EXPECT_EQ(CompareRounds(program, {{5, false}, {6, false}, {6, true}, {8, false}}), 2);
}

TEST(SmallBlockRounds, FallsBackWhenTheChangingBlockHasSideOne) {
  // A basis of one column: the restriction is a row of the diagonal block.
  const ConvexProgram program = LargeBlockProgram(6, 24, 6);
  EXPECT_EQ(CompareRounds(program, {{5, false}, {1, false}, {8, false}}), 1);
}

TEST(SmallBlockRounds, NeverUpdatesAProgramWithEqualities) {
  ConvexProgram program = LargeBlockProgram(5, 20, 4);
  program.AddEquality(ConvexProgram::Terms{{1, 1.0}, {2, 1.0}}, 0.05);
  EXPECT_EQ(CompareRounds(program, {{4, false}, {6, false}}), 0);
}

}  // namespace
}  // namespace gig
