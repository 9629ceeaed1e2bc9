// The risk measures and Monte Carlo intervals against independent
// computations: quantile and CVaR of random weighted outcomes by their
// definitions (brute_force_failures.h), Φ⁻¹ at known values, and the
// quantile interval's order statistics against a binomial summed here.
#include <gtest/gtest.h>

#include <random>

#include "brute_force_failures.h"
#include "monte_carlo_interval.h"
#include "risk_measure.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

TEST(RiskMeasure, QuantileAndCvarOfRandomWeightedOutcomesMatchTheirDefinitions) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> size(1, 40), level(0, 5);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<WeightedValue> outcomes;
    std::vector<testing::Outcome> ref;
    const int n = size(rng);
    for (int i = 0; i < n; ++i) {
      // Few distinct values (ties, as λ₂ of symmetric patterns), some weights 0.
      const double v = trial % 2 ? level(rng) * 0.25 : unit(rng);
      const double w = unit(rng) < 0.1 ? 0.0 : unit(rng);
      outcomes.push_back({v, w});
      ref.push_back({v, w});
    }
    double total = 0.0;
    for (const auto& o : outcomes) total += o.weight;
    if (total == 0.0) continue;
    const double alpha = trial % 5 == 0 ? 1.0 : 0.01 + 0.98 * unit(rng);
    EXPECT_EQ(outcomes[QuantileIndex(outcomes, alpha)].value, testing::RefQuantile(ref, alpha))
        << trial;
    EXPECT_GT(outcomes[QuantileIndex(outcomes, alpha)].weight, 0.0);
    EXPECT_NEAR(LowerTailMean(outcomes, alpha), testing::RefLowerCvar(ref, alpha), 1e-12) << trial;
    EXPECT_NEAR(Expectation(outcomes), testing::RefExpectation(ref), 1e-12);
  }
  // α = 1: the CVaR is the expectation.
  const std::vector<WeightedValue> o = {{1.0, 0.2}, {3.0, 0.5}, {2.0, 0.3}};
  EXPECT_NEAR(LowerTailMean(o, 1.0), Expectation(o), 1e-15);
  // CVaR_0.1 of {1 w.p. 0.2, ...} is 1; the 0.5-quantile is 2 (F(2) = 0.5).
  EXPECT_DOUBLE_EQ(LowerTailMean(o, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(o[QuantileIndex(o, 0.5)].value, 2.0);
  EXPECT_DOUBLE_EQ(o[QuantileIndex(o, 0.51)].value, 3.0);
}

TEST(MonteCarloInterval, NormalQuantileAtKnownValues) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.995), 2.5758293035489004, 1e-13);
  EXPECT_NEAR(NormalQuantile(0.01), -2.3263478740408408, 1e-13);
  EXPECT_NEAR(NormalQuantile(1e-10), -6.361340902404056, 1e-11);
}

TEST(MonteCarloInterval, QuantileIntervalIsTheOrderStatisticsOfTheBinomialTails) {
  // N = 50, α = 0.2: l the largest with P(B ≤ l − 1) ≤ 0.025, u the smallest
  // with P(B ≥ u) ≤ 0.025, B ~ B(50, 0.2), summed term by term here.
  const int n = 50;
  const double alpha = 0.2;
  std::vector<double> pmf(n + 1);
  for (int k = 0; k <= n; ++k)
    pmf[k] = static_cast<double>(testing::Binomial(n, k)) * std::pow(alpha, k) *
             std::pow(1 - alpha, n - k);
  int l = 0;
  for (double below = 0.0; below + pmf[l] <= 0.025; ++l) below += pmf[l];
  int u = n + 1;
  for (double above = 0.0; above + pmf[u - 1] <= 0.025; --u) above += pmf[u - 1];
  std::vector<double> sorted;
  for (int k = 1; k <= n; ++k) sorted.push_back(k);  // X₍ₖ₎ = k
  const Interval i = QuantileInterval(sorted, alpha, 0.95, -1.0);
  EXPECT_EQ(i.lower, l);
  EXPECT_EQ(i.upper, u);
  EXPECT_LT(i.lower, alpha * n);
  EXPECT_GT(i.upper, alpha * n);
}

TEST(MonteCarloInterval, MeanIntervalIsTheNormalOne) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8};
  const Interval i = MeanInterval(x, 0.95);
  const double sd = std::sqrt(42.0 / 7.0);  // Σ(x − 4.5)² = 42
  EXPECT_NEAR(i.standard_error, sd / std::sqrt(8.0), 1e-15);
  EXPECT_NEAR(i.lower, 4.5 - 1.959963984540054 * sd / std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(i.upper, 4.5 + 1.959963984540054 * sd / std::sqrt(8.0), 1e-12);
}

}  // namespace
}  // namespace gig::mas
