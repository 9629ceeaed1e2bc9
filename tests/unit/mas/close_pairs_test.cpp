// The start-position check's grid search (close_pairs.h) against the double
// loop it replaced, on random robots in layers, clustered or spread, with
// and without pairs that are too close.
#include "../../../games/mas_connectivity/src/close_pairs.h"

#include <gtest/gtest.h>

#include <random>

namespace gig::mas {
namespace GIG_TEST_LOCAL {

std::optional<std::pair<int, int>> DoubleLoop(const Eigen::MatrixXd& x,
                                              const std::function<double(int, int)>& rho) {
  for (int a = 0; a < x.rows(); ++a)
    for (int b = a + 1; b < x.rows(); ++b)
      if ((x.row(a) - x.row(b)).norm() < rho(a, b) - 1e-12) return std::make_pair(a, b);
  return std::nullopt;
}

TEST(FirstTooClosePair, IsTheDoubleLoopsFirstPairOnRandomLayers) {
  std::mt19937 rng(7);
  int found = 0, clean = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 150);
    const double box = std::uniform_real_distribution<double>(0.5, 40.0)(rng);
    const double in_layer = std::uniform_real_distribution<double>(0.0, 1.5)(rng);
    const double cross = std::uniform_real_distribution<double>(0.0, 1.5)(rng);
    std::uniform_real_distribution<double> u(-box, box);
    Eigen::MatrixXd x(n, 3);
    std::vector<int> layer(n);
    for (int r = 0; r < n; ++r) {
      layer[r] = static_cast<int>(rng() % 3);
      x.row(r) << u(rng), u(rng), 1.2 * layer[r];
      if (trial % 4 == 0 && r > 0 && rng() % 5 == 0) x.row(r) = x.row(r - 1);  // a repeat
    }
    const auto rho = [&](int a, int b) { return layer[a] == layer[b] ? in_layer : cross; };
    const auto expected = DoubleLoop(x, rho);
    EXPECT_EQ(FirstTooClosePair(x, std::max(in_layer, cross), rho), expected) << "trial " << trial;
    (expected ? found : clean) += 1;
  }
  // Both outcomes were exercised.
  EXPECT_GT(found, 50);
  EXPECT_GT(clean, 50);
}

TEST(FirstTooClosePair, NoMinimumDistanceOrOneRobotHasNoPair) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, 3);  // three robots at one point
  EXPECT_FALSE(FirstTooClosePair(x, 0.0, [](int, int) { return 0.0; }));
  EXPECT_FALSE(FirstTooClosePair(x.topRows(1), 1.0, [](int, int) { return 1.0; }));
  EXPECT_EQ(FirstTooClosePair(x, 1.0, [](int, int) { return 1.0; }), std::make_pair(0, 1));
}

TEST(FirstTooClosePair, AWideBoxWithATinyDistanceStillFindsThePair) {
  // 10⁶ apart with ρ = 10⁻⁹: the cells are widened to fit their index, and
  // the pair 10⁻¹⁰ apart is found.
  Eigen::MatrixXd x(3, 3);
  x << -1e6, 0, 0, 1e6, 5, 0, 1e6, 5 + 1e-10, 0;
  EXPECT_EQ(FirstTooClosePair(x, 1e-9, [](int, int) { return 1e-9; }), std::make_pair(1, 2));
}

}  // namespace
}  // namespace gig::mas
