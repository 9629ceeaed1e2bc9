// Polishing an interior-point LP solution onto its optimal face.
#include <gtest/gtest.h>

#include "gig/finite/lp_polish.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

// max x₀ + x₁ on the simplex {x ≥ 0, x₀ + x₁ + x₂ = 1}: the optimal face is
// the edge x₂ = 0, value 1. A point 1e-6 inside (as an interior-point
// solver leaves it) is moved onto the edge, exactly optimal.
TEST(FiniteLpPolishTest, InteriorPointNearOptimalFaceBecomesExactlyOptimal) {
  ConvexProgram p(3);
  p.objective() << 1, 1, 0;
  for (int i = 0; i < 3; ++i) p.AddInequality(-Eigen::RowVectorXd::Unit(3, i), 0.0);
  p.AddEquality(Eigen::RowVectorXd::Ones(3), 1.0);
  Eigen::VectorXd y(3);
  y << 0.4 - 5e-7, 0.6 - 5e-7, 1e-6;
  const std::optional<Eigen::VectorXd> z = PolishLpSolution(p, y);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(p.objective().dot(*z), 1.0, 1e-15);
  EXPECT_LE(p.MaxViolation(*z), 1e-15);
  EXPECT_NEAR((*z)[0], 0.4, 1e-6);  // stays near y: a projection, not a jump to a vertex
}

// Far from every constraint nothing is active, nothing changes.
TEST(FiniteLpPolishTest, PointAwayFromTheBoundaryIsLeftAlone) {
  ConvexProgram p(2);
  p.objective() << 1, 0;
  for (int i = 0; i < 2; ++i) {
    p.AddInequality(-Eigen::RowVectorXd::Unit(2, i), 0.0);
    p.AddInequality(Eigen::RowVectorXd::Unit(2, i), 1.0);
  }
  EXPECT_FALSE(PolishLpSolution(p, Eigen::Vector2d(0.5, 0.5)).has_value());
}

}  // namespace
}  // namespace gig::finite
