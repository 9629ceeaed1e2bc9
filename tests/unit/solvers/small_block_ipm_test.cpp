// The small-block interior-point method (plugins/solvers/subspace/
// small_block_ipm.h) against CSDP on the same programs: random programs of
// the restricted programs' shape (a small dense LMI in every variable, a
// 3-entry cone per pair of variables, linear rows), the same optimum to 1e-6
// relative, a point that meets every constraint to 1e-7, and a dual bound at
// least the optimum; a plain LP and a minimum-eigenvalue program.
#include <gtest/gtest.h>

#include <random>

#include "csdp_solver.h"
#include "small_block_ipm.h"
#include "test_programs.h"

namespace gig {
namespace {

// max t  s.t.  B0 + Σᵢ xᵢBᵢ − tI ⪰ 0 (side k), ‖(x₂ⱼ₋₁, x₂ⱼ)‖ ≤ rⱼ for each
// pair, and a few rows aᵀx ≤ b that hold at x = 0.
ConvexProgram RestrictedShape(unsigned seed, int k, int pairs, int rows) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = 1 + 2 * pairs;
  ConvexProgram program(n);
  program.objective()(0) = 1.0;
  const Eigen::MatrixXd b0 = RandomPositiveDefinite(k, rng);
  std::vector<Eigen::MatrixXd> coefficients(n);
  coefficients[0] = -Eigen::MatrixXd::Identity(k, k);
  for (int i = 1; i < n; ++i) coefficients[i] = 0.3 * RandomSymmetric(k, rng);
  program.AddLmi(LmiBlock::FromDense(b0, coefficients, "restricted"));
  AddPairCones(program, pairs, rng, unit);
  for (int r = 0; r < rows; ++r) {
    const int a = 1 + static_cast<int>((unit(rng) + 1.0) * pairs) % (n - 1);
    const int b = 1 + (a + 2) % (n - 1);
    program.AddInequality(ConvexProgram::Terms{{a, unit(rng)}, {b, unit(rng)}}, 0.1 + 0.2 * (1.0 + unit(rng)));
  }
  return program;
}

void ExpectSameOptimumAsCsdp(const ConvexProgram& program, const sdp::SmallBlockOptions& options = {}) {
  CsdpSolver csdp;
  const SolveResult truth = csdp.Solve(program);
  ASSERT_TRUE(IsUsable(truth.status)) << truth.solver_message;
  const SolveResult r = sdp::SolveSmallBlocks(program, options);
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  const double scale = std::max(1.0, std::abs(truth.objective));
  EXPECT_NEAR(r.objective, truth.objective, 1e-6 * scale) << r.solver_message;
  EXPECT_LE(program.MaxViolation(r.y), 1e-7) << r.solver_message;
  EXPECT_GE(r.dual_objective, truth.objective - 1e-7 * scale) << r.solver_message;
  EXPECT_NEAR(r.dual_objective, r.objective, 1e-7 * scale) << r.solver_message;
}

TEST(SmallBlockIpm, SameOptimumAsCsdpOnProgramsOfTheRestrictedShape) {
  const struct {
    int k, pairs, rows;
  } shapes[] = {{4, 10, 0}, {12, 40, 20}, {25, 120, 60}};
  unsigned seed = 1;
  for (const auto& s : shapes)
    for (int repeat = 0; repeat < 2; ++repeat, ++seed) {
      SCOPED_TRACE("k " + std::to_string(s.k) + ", pairs " + std::to_string(s.pairs) + ", seed " +
                   std::to_string(seed));
      ExpectSameOptimumAsCsdp(RestrictedShape(seed, s.k, s.pairs, s.rows));
    }
}

// The Schur complement solved as D + CᵀC (low_rank_schur.h) where the
// restricted block has few rows against the variables, as the subspace
// solver's rounds at a network's scale: the same optimum as CSDP whether it
// is chosen (kAuto), forced, or not used; and the same iterations as the
// formed M to within a few.
TEST(SmallBlockIpm, LowRankSchurGivesTheSameOptimumAsCsdp) {
  const struct {
    int k, pairs, rows;
  } shapes[] = {{3, 40, 0}, {4, 100, 30}, {6, 120, 0}, {9, 130, 40}};
  unsigned seed = 101;
  for (const auto& s : shapes)
    for (int repeat = 0; repeat < 2; ++repeat, ++seed) {
      SCOPED_TRACE("k " + std::to_string(s.k) + ", pairs " + std::to_string(s.pairs) + ", seed " +
                   std::to_string(seed));
      const ConvexProgram program = RestrictedShape(seed, s.k, s.pairs, s.rows);
      for (const sdp::SchurMethod method :
           {sdp::SchurMethod::kAuto, sdp::SchurMethod::kLowRank, sdp::SchurMethod::kDense}) {
        sdp::SmallBlockOptions options;
        options.schur = method;
        ExpectSameOptimumAsCsdp(program, options);
      }
      sdp::SmallBlockOptions low, dense;
      low.schur = sdp::SchurMethod::kLowRank;
      dense.schur = sdp::SchurMethod::kDense;
      const SolveResult a = sdp::SolveSmallBlocks(program, low), b = sdp::SolveSmallBlocks(program, dense);
      EXPECT_NEAR(a.iterations, b.iterations, 3);
      EXPECT_NEAR(a.objective, b.objective, 1e-7 * std::max(1.0, std::abs(b.objective)));
    }
}

TEST(SmallBlockIpm, MinimumEigenvalueAndLp) {
  std::mt19937 rng(7);
  const Eigen::MatrixXd m = RandomSymmetric(9, rng);
  const SolveResult r = sdp::SolveSmallBlocks(MinEigenvalueProgram(m));
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.objective, MinEigenvalue(m), 1e-7);
  ExpectSameOptimumAsCsdp(SmallLp());
}

}  // namespace
}  // namespace gig
