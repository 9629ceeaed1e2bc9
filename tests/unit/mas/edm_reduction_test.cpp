// Facial reduction of the paper's EDM constraint −C Z′ C ⪰ 0 (ReduceEdm,
// EdmMatrix): the feasible moves are exactly the affine maps Δᵢ = Bᵀxᵢ + c
// (in x, y) that leave the other players' robots fixed, and on them the full
// n×n LMI is PSD exactly when the small reduced block is.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "gig/mas/operator_program.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::MinEigenvalue;

// −C Z′ C from the definition, Z′ᵢⱼ = ‖xᵢ − xⱼ‖² + 2(δᵢ − δⱼ)ᵀ(xᵢ − xⱼ).
Eigen::MatrixXd RefEdm(const Eigen::MatrixXd& x, const Eigen::MatrixXd& d) {
  const auto n = x.rows();
  Eigen::MatrixXd z(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::RowVector3d dx = x.row(i) - x.row(j);
      z(i, j) = dx.squaredNorm() + 2.0 * (d.row(i) - d.row(j)).dot(dx);
    }
  const Eigen::MatrixXd c =
      Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / double(n));
  return -c * z * c;
}

Eigen::MatrixXd Orthonormal(const Eigen::MatrixXd& a) {
  if (a.cols() == 0) return a;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU);
  int rank = 0;
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k)
    if (svd.singularValues()(k) > 1e-9 * std::max(1.0, svd.singularValues()(0))) ++rank;
  return svd.matrixU().leftCols(rank);
}

// The moves (x, y of each controlled robot, 2m) of every affine map
// Δᵢ = (Bᵀxᵢ + c) in the plane that is zero on the robots not controlled.
Eigen::MatrixXd ReferenceMoveSpace(const Eigen::MatrixXd& x, const std::vector<int>& controlled) {
  const int n = static_cast<int>(x.rows());
  // θ = [B(0,0), B(1,0), B(2,0), c(0), B(0,1), B(1,1), B(2,1), c(1)].
  auto row_map = [&](int i) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 8);
    for (int a = 0; a < 2; ++a) {
      m.block(a, 4 * a, 1, 3) = x.row(i);
      m(a, 4 * a + 3) = 1.0;
    }
    return m;
  };
  std::vector<bool> is_c(n, false);
  for (int c : controlled) is_c[c] = true;
  Eigen::MatrixXd fixed(0, 8);
  for (int i = 0; i < n; ++i)
    if (!is_c[i]) {
      fixed.conservativeResize(fixed.rows() + 2, Eigen::NoChange);
      fixed.bottomRows(2) = row_map(i);
    }
  Eigen::MatrixXd null_space;
  if (fixed.rows() == 0) {
    null_space = Eigen::MatrixXd::Identity(8, 8);
  } else {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(fixed, Eigen::ComputeFullV);
    int rank = 0;
    for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k)
      if (svd.singularValues()(k) > 1e-9 * std::max(1.0, svd.singularValues()(0))) ++rank;
    null_space = svd.matrixV().rightCols(8 - rank);
  }
  Eigen::MatrixXd moves(2 * controlled.size(), 8);
  for (size_t q = 0; q < controlled.size(); ++q) moves.middleRows(2 * q, 2) = row_map(controlled[q]);
  return Orthonormal(moves * null_space);
}

Eigen::MatrixXd FullDisplacement(int n, const std::vector<int>& controlled,
                                 const Eigen::VectorXd& delta) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, 3);
  for (size_t q = 0; q < controlled.size(); ++q)
    d.row(controlled[q]).head<2>() = delta.segment<2>(2 * static_cast<long>(q)).transpose();
  return d;
}

double ProjectorDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  if (a.cols() == 0) return 0.0;
  return (a * a.transpose() - b * b.transpose()).cwiseAbs().maxCoeff();
}

// The two properties on one configuration: (1) moves in the span: full LMI
// PSD ⇔ reduced block PSD; (2) moves with a component outside: indefinite.
void CheckReductionIsExact(const Eigen::MatrixXd& x, const std::vector<int>& controlled,
                           const EdmReduction& red, std::mt19937& rng) {
  const int n = static_cast<int>(x.rows());
  const int p = static_cast<int>(red.basis.cols());
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  int psd = 0, not_psd = 0;
  if (p > 0) {
    ASSERT_EQ(static_cast<int>(red.lmi_terms.size()), p);
    for (int k = 0; k < 400; ++k) {
      Eigen::VectorXd t(p);
      for (auto& v : t) v = gauss(rng);
      t *= std::pow(10.0, -2.0 + 3.0 * unif(rng)) / t.norm();
      Eigen::MatrixXd block = Eigen::MatrixXd::Identity(red.rank, red.rank);
      for (int j = 0; j < p; ++j) block += t(j) * red.lmi_terms[j];
      const double reduced = MinEigenvalue(block);
      const Eigen::MatrixXd d = FullDisplacement(n, controlled, red.basis * t);
      const Eigen::MatrixXd full = EdmMatrix(x, d);
      ASSERT_LT((full - RefEdm(x, d)).cwiseAbs().maxCoeff(), 1e-10);
      const double full_min = MinEigenvalue(full);
      if (reduced >= 0.0) {
        ++psd;
        EXPECT_GE(full_min, -1e-9) << "t = " << t.transpose() << ", reduced " << reduced;
      } else if (reduced < -1e-3) {
        ++not_psd;
        EXPECT_LT(full_min, -1e-9) << "t = " << t.transpose() << ", reduced " << reduced;
      }
    }
    EXPECT_GT(psd, 20);
    EXPECT_GT(not_psd, 20);
  }
  // Moves with a component outside the span.
  const int dim = 2 * static_cast<int>(controlled.size());
  if (p < dim) {
    for (int k = 0; k < 50; ++k) {
      Eigen::VectorXd v(dim);
      for (auto& e : v) e = gauss(rng);
      if (p > 0) v -= red.basis * (red.basis.transpose() * v);
      v *= 1e-3 / v.norm();
      // Plus some component inside the span, which must not rescue it.
      Eigen::VectorXd inside = Eigen::VectorXd::Zero(dim);
      if (p > 0) {
        Eigen::VectorXd t(p);
        for (auto& e : t) e = 0.05 * gauss(rng);
        inside = red.basis * t;
      }
      const Eigen::MatrixXd d = FullDisplacement(n, controlled, v + inside);
      EXPECT_LT(MinEigenvalue(EdmMatrix(x, d)), -1e-9) << "outside move " << v.transpose();
    }
  }
}

TEST(ReduceEdm, Case1UavsCanOnlyTranslateTogether) {
  const auto model = testing::MakeCase1Model();
  const Eigen::MatrixXd& x = model->initial_positions();
  const std::vector<int> p1 = {0, 1};
  const EdmReduction red = ReduceEdm(x, p1);
  EXPECT_EQ(red.rank, 3);
  ASSERT_EQ(red.basis.rows(), 4);
  ASSERT_EQ(red.basis.cols(), 2);
  EXPECT_LT((red.basis.transpose() * red.basis - Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-10);
  for (int k = 0; k < 2; ++k)  // both UAVs make the same move
    EXPECT_LT((red.basis.block(0, k, 2, 1) - red.basis.block(2, k, 2, 1)).norm(), 1e-10);
  Eigen::MatrixXd translation(4, 2);
  translation << 1, 0, 0, 1, 1, 0, 0, 1;
  EXPECT_LT(ProjectorDistance(red.basis, translation / std::sqrt(2.0)), 1e-10);
  EXPECT_LT(ProjectorDistance(red.basis, ReferenceMoveSpace(x, p1)), 1e-9);

  std::mt19937 rng(3);
  CheckReductionIsExact(x, p1, red, rng);

  // One UAV alone by 1e-3, along x or along y: indefinite.
  for (int axis = 0; axis < 2; ++axis)
    for (int uav = 0; uav < 2; ++uav) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(8, 3);
      d(uav, axis) = 1e-3;
      EXPECT_LT(MinEigenvalue(EdmMatrix(x, d)), -1e-9) << "uav " << uav << " axis " << axis;
    }
  // The common translation itself keeps it PSD.
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(8, 3);
  d.row(0) << 0.1, -0.15, 0;
  d.row(1) << 0.1, -0.15, 0;
  EXPECT_GE(MinEigenvalue(EdmMatrix(x, d)), -1e-9);
}

TEST(ReduceEdm, Case1UgvMoveSpaceMatchesAffineMaps) {
  const auto model = testing::MakeCase1Model();
  const Eigen::MatrixXd& x = model->initial_positions();
  const std::vector<int> p2 = {2, 3, 4, 5, 6, 7};
  const EdmReduction red = ReduceEdm(x, p2);
  // Fixed UAVs (3,1,1.2), (3,2,1.2): Δᵢ = (xᵢ − 3) b₁ − 1.2 b₃, 4 dimensions.
  EXPECT_EQ(red.basis.cols(), 4);
  EXPECT_LT(ProjectorDistance(red.basis, ReferenceMoveSpace(x, p2)), 1e-9);
  std::mt19937 rng(4);
  CheckReductionIsExact(x, p2, red, rng);
}

TEST(ReduceEdm, RandomGenericPositionsHaveExactlyTheAffineMoveSpace) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 7;
    const int fixed = trial % 6;  // 0 … 5 robots not controlled
    Eigen::MatrixXd x(n, 3);
    for (int i = 0; i < n; ++i) x.row(i) << coord(rng), coord(rng), coord(rng);
    std::vector<int> controlled;
    for (int i = fixed; i < n; ++i) controlled.push_back(i);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", fixed " + std::to_string(fixed));
    const EdmReduction red = ReduceEdm(x, controlled);
    EXPECT_EQ(red.rank, 3);
    // Generic: 8 affine parameters, 2 equations per fixed robot.
    EXPECT_EQ(red.basis.cols(), std::max(0, 8 - 2 * fixed));
    EXPECT_LT(ProjectorDistance(red.basis, ReferenceMoveSpace(x, controlled)), 1e-8);
    if (red.basis.cols() > 0)
      EXPECT_LT((red.basis.transpose() * red.basis -
                 Eigen::MatrixXd::Identity(red.basis.cols(), red.basis.cols()))
                    .norm(),
                1e-10);
    CheckReductionIsExact(x, controlled, red, rng);
  }
}

TEST(ReduceEdm, RandomTwoLayerPositionsHaveExactlyTheAffineMoveSpace) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    auto model = testing::MakeRandomModel(rng, 2 + trial % 2, 5, 0.5, 3.0);
    const Eigen::MatrixXd& x = model->initial_positions();
    // Alternate: the top layer moves, the bottom layer moves.
    const auto& robots = model->layers()[trial % 2 == 0 ? 0 : 1].robots;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const EdmReduction red = ReduceEdm(x, robots);
    EXPECT_LT(ProjectorDistance(red.basis, ReferenceMoveSpace(x, robots)), 1e-8);
    CheckReductionIsExact(x, robots, red, rng);
  }
}

}  // namespace
}  // namespace gig::mas
