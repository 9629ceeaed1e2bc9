// The paper's weight f(d) = δ^((c₁ − d)/(c₁ − c₂)) on squared distance d.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

TEST(ExponentialDecay, IsOneAtC1AndDeltaAtC2) {
  for (auto [delta, c1, c2] : {std::tuple{0.1, 2.0, 6.0}, std::tuple{0.1, 1.0, 1.2},
                               std::tuple{0.3, 0.5, 4.0}}) {
    for (bool cap : {false, true})
      for (bool cutoff : {false, true}) {
        const ExponentialDecay f(delta, c1, c2, cap, cutoff);
        EXPECT_NEAR(f.Value(c1), 1.0, 1e-14);
        EXPECT_NEAR(f.Value(c2), delta, 1e-14);  // c₂ itself is not beyond the cut-off
      }
  }
}

TEST(ExponentialDecay, MatchesPaperFormulaAndIsDecreasing) {
  const ExponentialDecay f(0.1, 2.0, 6.0, false, false);
  const testing::PaperWeight ref{0.1, 2.0, 6.0};
  double previous = std::numeric_limits<double>::infinity();
  for (double d = 0.0; d <= 12.0; d += 0.25) {
    EXPECT_NEAR(f.Value(d), ref.Value(d), 1e-13 * std::max(1.0, ref.Value(d))) << "d = " << d;
    EXPECT_LT(f.Value(d), previous);
    EXPECT_GT(f.Value(d), 0.0);
    previous = f.Value(d);
  }
  // Uncapped: above 1 below c₁ (f(0) = δ^(c₁/(c₁−c₂)) = 0.1^(−1/2)).
  EXPECT_NEAR(f.Value(0.0), std::sqrt(10.0), 1e-12);
}

TEST(ExponentialDecay, DerivativeMatchesCentralFiniteDifference) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dist(0.0, 10.0);
  for (bool cap : {false, true})
    for (bool cutoff : {false, true}) {
      const ExponentialDecay f(0.1, 2.0, 6.0, cap, cutoff);
      for (int k = 0; k < 200; ++k) {
        const double d = dist(rng);
        const double h = 1e-5;
        if (std::abs(d - 2.0) < 2 * h || std::abs(d - 6.0) < 2 * h) continue;  // kinks
        const double fd = (f.Value(d + h) - f.Value(d - h)) / (2 * h);
        EXPECT_NEAR(f.Derivative(d), fd, 1e-8) << "d = " << d << " cap " << cap << " cutoff "
                                               << cutoff;
      }
    }
  // Strictly negative where neither cap nor cut-off applies.
  const ExponentialDecay f(0.1, 2.0, 6.0, true, true);
  EXPECT_LT(f.Derivative(4.0), 0.0);
  EXPECT_NEAR(f.Derivative(4.0), testing::PaperWeight{}.Derivative(4.0), 1e-14);
}

TEST(ExponentialDecay, CapHoldsOneBelowC1AndCutoffZeroBeyondC2) {
  const ExponentialDecay capped(0.1, 2.0, 6.0, true, false);
  const ExponentialDecay cut(0.1, 2.0, 6.0, false, true);
  const ExponentialDecay plain(0.1, 2.0, 6.0, false, false);
  for (double d : {0.0, 0.5, 1.0, 1.999}) {
    EXPECT_DOUBLE_EQ(capped.Value(d), 1.0);
    EXPECT_DOUBLE_EQ(capped.Derivative(d), 0.0);
    EXPECT_GT(cut.Value(d), 1.0);  // cut-off alone does not cap
  }
  for (double d : {6.001, 7.0, 100.0}) {
    EXPECT_DOUBLE_EQ(cut.Value(d), 0.0);
    EXPECT_DOUBLE_EQ(cut.Derivative(d), 0.0);
    EXPECT_GT(capped.Value(d), 0.0);  // cap alone does not cut
  }
  // Between c₁ and c₂ neither option changes anything.
  for (double d : {2.5, 4.0, 5.9}) {
    EXPECT_DOUBLE_EQ(capped.Value(d), plain.Value(d));
    EXPECT_DOUBLE_EQ(cut.Value(d), plain.Value(d));
    EXPECT_DOUBLE_EQ(cut.Derivative(d), plain.Derivative(d));
  }
  // Continuity of the cap at c₁ (f(c₁) = 1), jump of the cut-off at c₂.
  EXPECT_NEAR(capped.Value(2.0 + 1e-9), 1.0, 1e-9);
  EXPECT_NEAR(cut.Value(6.0 - 1e-9), 0.1, 1e-9);
}

}  // namespace
}  // namespace gig::mas

namespace gig::mas {
namespace GIG_TEST_LOCAL {

// The variant `of: distance`: f applied to ‖xᵢ − xⱼ‖, the game still passing
// squared distances z, so Value(z) = f(√z) and Derivative(z) = f′(√z)/(2√z).
TEST(ExponentialDecayOfDistance, IsThePaperFormulaOfTheDistance) {
  const ExponentialDecay f(0.1, 1.0, 1.2, false, false, /*of_distance=*/true);
  const testing::PaperWeight ref{0.1, 1.0, 1.2};
  for (double d = 0.1; d <= 4.0; d += 0.1)
    EXPECT_NEAR(f.Value(d * d), ref.Value(d), 1e-13 * std::max(1.0, ref.Value(d))) << "d = " << d;
  EXPECT_NEAR(f.Value(1.2 * 1.2), 0.1, 1e-14);  // a UAV 1.2 above a UGV: weight δ
}

TEST(ExponentialDecayOfDistance, DerivativeMatchesCentralFiniteDifferenceInZ) {
  const ExponentialDecay f(0.1, 1.0, 1.2, false, false, true);
  for (double z = 0.3; z < 5.0; z += 0.37) {
    const double h = 1e-6;
    const double fd = (f.Value(z + h) - f.Value(z - h)) / (2 * h);
    EXPECT_NEAR(f.Derivative(z), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "z = " << z;
  }
}

}  // namespace
}  // namespace gig::mas
