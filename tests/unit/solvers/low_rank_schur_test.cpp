// LowRankSchur (plugins/solvers/subspace/low_rank_schur.h): M Δz = h for
// M = D + CᵀC solved without forming M, against a dense Cholesky solve of
// the formed M; variables that D does not reach (T), several right-hand
// sides, ill-conditioned D; and the forms it must refuse.
#include "low_rank_schur.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace gig {
namespace {

// D: 2 × 2 positive definite blocks on the first 2·pairs variables, a few
// couplings between neighbouring blocks, nothing on the last `free`
// variables; C: r × m random. `spread` scales the blocks from 1 down to
// 10^-spread (an interior-point method's late iterations).
struct Parts {
  SparseMatrix d;
  Eigen::MatrixXd c;
};

Parts RandomParts(std::mt19937& rng, int pairs, int free, int r, double spread) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int m = 2 * pairs + free;
  std::vector<Eigen::Triplet<double>> entries;
  for (int p = 0; p < pairs; ++p) {
    Eigen::Matrix2d a;
    a << unit(rng), unit(rng), unit(rng), unit(rng);
    Eigen::Matrix2d b = a * a.transpose() + 0.1 * Eigen::Matrix2d::Identity();
    b *= std::pow(10.0, -spread * (p % 7) / 6.0);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) entries.emplace_back(2 * p + i, 2 * p + j, b(i, j));
    if (p > 0 && p % 3 == 0) {  // a linear row's coupling: a small PSD 2 × 2 across blocks
      const double x = 0.01 * std::abs(unit(rng));
      entries.emplace_back(2 * p, 2 * p, x);
      entries.emplace_back(2 * p - 1, 2 * p - 1, x);
      entries.emplace_back(2 * p, 2 * p - 1, -x);
      entries.emplace_back(2 * p - 1, 2 * p, -x);
    }
  }
  Parts out{SparseMatrix(m, m), Eigen::MatrixXd(r, m)};
  out.d.setFromTriplets(entries.begin(), entries.end());
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < m; ++j) out.c(i, j) = unit(rng);
  return out;
}

TEST(LowRankSchur, SolvesAsTheFormedMatrixDoes) {
  std::mt19937 rng(3);
  int solved = 0;
  for (const int free : {0, 1, 3})
    for (const int r : {1, 9, 40})
      for (const double spread : {0.0, 6.0}) {
        SCOPED_TRACE("free " + std::to_string(free) + ", r " + std::to_string(r) + ", spread " +
                     std::to_string(spread));
        const int pairs = 30;
        Parts parts = RandomParts(rng, pairs, free, r, spread);
        const Eigen::MatrixXd dense = Eigen::MatrixXd(parts.d) + parts.c.transpose() * parts.c;
        const auto schur = sdp::LowRankSchur::Factor(parts.d, parts.c);
        if (free > r) {  // E = C_TᵀK⁻¹C_T has rank ≤ r < |T|: M is singular
          EXPECT_EQ(schur, nullptr);
          continue;
        }
        ASSERT_NE(schur, nullptr);
        const Eigen::LLT<Eigen::MatrixXd> truth(dense);
        ASSERT_EQ(truth.info(), Eigen::Success);
        for (int rhs = 0; rhs < 3; ++rhs) {
          const Eigen::VectorXd h = Eigen::VectorXd::Random(dense.rows());
          const auto dz = schur->Solve(h);
          ASSERT_TRUE(dz.has_value());
          const Eigen::VectorXd expected = truth.solve(h);
          EXPECT_LT((*dz - expected).norm(), 1e-8 * expected.norm());
          EXPECT_LT((dense * *dz - h).norm(), 1e-10 * (dense.norm() * dz->norm() + h.norm()));
          ++solved;
        }
      }
  EXPECT_GE(solved, 30);
}

TEST(LowRankSchur, RefusesWhatIsNotOfItsForm) {
  std::mt19937 rng(9);
  Parts parts = RandomParts(rng, 10, 2, 5, 0.0);
  // An entry in a row whose diagonal is zero (a T row).
  SparseMatrix d = parts.d;
  d.coeffRef(20, 3) = 0.5;
  d.coeffRef(3, 20) = 0.5;
  EXPECT_EQ(sdp::LowRankSchur::Factor(d, parts.c), nullptr);
  // D_SS indefinite.
  SparseMatrix indefinite = parts.d;
  indefinite.coeffRef(0, 1) = 10.0;
  indefinite.coeffRef(1, 0) = 10.0;
  EXPECT_EQ(sdp::LowRankSchur::Factor(indefinite, parts.c), nullptr);
  // Variables of T that C does not reach either: M singular.
  Eigen::MatrixXd c = parts.c;
  c.col(21).setZero();
  EXPECT_EQ(sdp::LowRankSchur::Factor(parts.d, c), nullptr);
  // Non-finite right-hand side: no solution.
  const auto schur = sdp::LowRankSchur::Factor(parts.d, parts.c);
  ASSERT_NE(schur, nullptr);
  Eigen::VectorXd h = Eigen::VectorXd::Ones(22);
  h(4) = std::nan("");
  EXPECT_FALSE(schur->Solve(h).has_value());
}

}  // namespace
}  // namespace gig
