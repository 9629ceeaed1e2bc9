// Brute-force vertex enumeration on polytopes whose vertices are known,
// degenerate ones included.
#include <gtest/gtest.h>

#include "gig/error.h"
#include "gig/finite/polytope_vertices.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

// The square pyramid with base [−1, 1]² at z = 0 and apex (0, 0, 1): four
// faces meet at the apex (a degenerate vertex, found from C(4, 3) = 4
// subsets) and the base has four simple vertices. Five vertices, the apex
// with 4 tight constraints, each base vertex with 3.
TEST(FinitePolytopeVerticesTest, SquarePyramidHasFiveVerticesAndADegenerateApex) {
  Eigen::MatrixXd g(5, 3);
  g << 1, 0, 1,  //  x + z ≤ 1
      -1, 0, 1,  // −x + z ≤ 1
      0, 1, 1,   //  y + z ≤ 1
      0, -1, 1,  // −y + z ≤ 1
      0, 0, -1;  // z ≥ 0
  const Eigen::VectorXd h = (Eigen::VectorXd(5) << 1, 1, 1, 1, 0).finished();
  const std::vector<PolytopeVertex> v = EnumerateVertices(g, h);
  ASSERT_EQ(v.size(), 5u);
  int apex = 0, base = 0;
  for (const PolytopeVertex& p : v) {
    if (p.point.isApprox(Eigen::Vector3d(0, 0, 1))) {
      ++apex;
      EXPECT_EQ(p.tight, (std::vector<int>{0, 1, 2, 3}));
    } else {
      ++base;
      EXPECT_EQ(p.tight.size(), 3u);
      EXPECT_DOUBLE_EQ(std::abs(p.point[0]), 1.0);
      EXPECT_DOUBLE_EQ(std::abs(p.point[1]), 1.0);
      EXPECT_DOUBLE_EQ(p.point[2], 0.0);
    }
  }
  EXPECT_EQ(apex, 1);
  EXPECT_EQ(base, 4);
}

// The unit cube scaled by 10⁶ and by 10⁻⁶: 8 vertices either way (the
// tolerance is relative to the terms, not absolute).
TEST(FinitePolytopeVerticesTest, ScaleDoesNotChangeTheVertices) {
  for (double s : {1e-6, 1.0, 1e6}) {
    Eigen::MatrixXd g(6, 3);
    g << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
    Eigen::VectorXd h(6);
    h << s, s, s, 0, 0, 0;
    EXPECT_EQ(EnumerateVertices(g, h).size(), 8u) << "scale " << s;
  }
}

TEST(FinitePolytopeVerticesTest, RefusesTooManySubsetsBeforeWorking) {
  const Eigen::MatrixXd g = Eigen::MatrixXd::Ones(40, 20);
  const Eigen::VectorXd h = Eigen::VectorXd::Ones(40);
  EXPECT_THROW(EnumerateVertices(g, h), Error);  // C(40, 20) ≈ 1.4·10¹¹
  EXPECT_EQ(BinomialSaturating(40, 20), 137846528820u);
  EXPECT_EQ(BinomialSaturating(16, 8), 12870u);
  EXPECT_EQ(BinomialSaturating(3, 5), 0u);
}

}  // namespace
}  // namespace gig::finite
