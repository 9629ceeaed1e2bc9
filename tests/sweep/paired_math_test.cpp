// The paired statistics' methods against independent truths: the t quantile
// against the closed-form t distribution, the exact Wilcoxon p-value against
// an enumeration of every sign assignment (ties and zeros included), the
// normal approximation against the exact distribution, and the bootstrap
// interval of the median against the exact distribution of a resampled median.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "paired_math.h"
#include "paired_truth.h"
#include "sweep_stats.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using sweep::BootstrapMedianInterval;
using sweep::Median;
using sweep::WilcoxonSignedRank;

TEST(PairedMath, TQuantileAgreesWithTheClosedFormDistribution) {
  // The closed form itself against printed values (NIST/SEMATECH e-Handbook 1.3.6.7.2).
  EXPECT_NEAR(TQuantile975ByBisection(1), 12.706, 1e-3);
  EXPECT_NEAR(TQuantile975ByBisection(4), 2.776, 1e-3);
  EXPECT_NEAR(TQuantile975ByBisection(9), 2.262, 1e-3);
  EXPECT_NEAR(TQuantile975ByBisection(30), 2.042, 1e-3);
  for (int df = 1; df <= 60; ++df)
    EXPECT_NEAR(sweep::StudentT975(df), TQuantile975ByBisection(df), 1e-9 * TQuantile975ByBisection(df)) << df;
}

TEST(PairedMath, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(Median({-1}), -1);
}

TEST(PairedMath, ExactWilcoxonEqualsTheEnumerationOfEverySignAssignment) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + rng() % 16;
    std::vector<double> d;
    for (std::size_t i = 0; i < n; ++i) {
      // Small integers (ties and zeros are common), or continuous values.
      const bool coarse = trial % 2 == 0;
      d.push_back(coarse ? static_cast<double>(static_cast<int>(rng() % 9) - 4)
                         : std::ldexp(static_cast<double>(rng() >> 11), -53) * 2 - 1);
    }
    const auto got = WilcoxonSignedRank(d);
    const auto truth = WilcoxonByEnumeration(d);
    ASSERT_EQ(got.n, truth.n);
    if (truth.n == 0) {
      EXPECT_FALSE(got.p.has_value());
      continue;
    }
    EXPECT_DOUBLE_EQ(got.w_plus, truth.w_plus);
    ASSERT_TRUE(got.p.has_value());
    EXPECT_NEAR(*got.p, truth.p, 1e-12) << "trial " << trial;
    EXPECT_EQ(got.method.rfind("exact", 0), 0u) << got.method;
  }
}

TEST(PairedMath, WilcoxonOfTenPositiveDifferencesIsTwoIn1024) {
  // All positive: W+ = 55, the largest; P(W+ ≥ 55) = 2^-10, two-sided 2^-9.
  const auto r = WilcoxonSignedRank({0.1, 0.3, 0.2, 0.5, 0.4, 0.9, 0.7, 0.6, 1.0, 0.8});
  EXPECT_EQ(r.method, "exact");
  EXPECT_DOUBLE_EQ(r.w_plus, 55);
  EXPECT_DOUBLE_EQ(*r.p, 2.0 / 1024);
  // A zero difference is dropped: the same test on n = 10.
  auto with_zero = WilcoxonSignedRank({0.1, 0.3, 0.2, 0.5, 0.4, 0.9, 0.7, 0.6, 1.0, 0.8, 0.0});
  EXPECT_EQ(with_zero.n, 10u);
  EXPECT_DOUBLE_EQ(*with_zero.p, 2.0 / 1024);
  EXPECT_FALSE(WilcoxonSignedRank({0, 0, 0}).p.has_value());
}

// P(W+ ≤ w) exactly for ranks 1..n (no ties) by counting subsets, a second way.
double ExactLowerTail(int n, int w) {
  std::vector<double> count(static_cast<std::size_t>(n * (n + 1) / 2 + 1), 0);
  count[0] = 1;
  for (int r = 1; r <= n; ++r)
    for (int s = static_cast<int>(count.size()) - 1; s >= r; --s) count[s] += count[s - r];
  double le = 0;
  for (int s = 0; s <= w; ++s) le += count[s];
  return le / std::ldexp(1.0, n);
}

TEST(PairedMath, AboveTwentyFiveTheNormalApproximationIsUsedAndClose) {
  // 40 distinct differences, the 22 smallest in size negative: W− = 1 + … + 22 = 253, W+ = 820 − 253.
  std::vector<double> d;
  for (int i = 1; i <= 40; ++i) d.push_back(i <= 22 ? -i : i);
  const auto r = WilcoxonSignedRank(d);
  EXPECT_EQ(r.method, "normal approximation (tie and continuity corrected)");
  EXPECT_DOUBLE_EQ(r.w_plus, 820 - 253);
  // R's formula: z = (W+ − n(n+1)/4 − ½) / sqrt(n(n+1)(2n+1)/24), p = 2(1 − Φ(|z|)).
  const double z = (567 - 410 - 0.5) / std::sqrt(40.0 * 41 * 81 / 24);
  EXPECT_NEAR(*r.p, std::erfc(z / std::sqrt(2.0)), 1e-14);
  // And at p ≈ 0.035 the approximation is within 5 % of the exact tail (counted here; 3.0 % off).
  const double exact = 2 * ExactLowerTail(40, 253);  // W+ = 567 is as extreme as W+ = 253
  EXPECT_NEAR(*r.p, exact, 0.05 * exact);
  // Ties lower the variance by Σ(t³ − t)/48: 26 differences of size 1 (one tie group of 26), 20 positive.
  std::vector<double> tied(26, 1.0);
  for (int i = 0; i < 6; ++i) tied[i] = -1;
  const auto t = WilcoxonSignedRank(tied);
  const double mid = 13.5;  // every mid-rank
  const double w = 20 * mid, mean = 26.0 * 27 / 4;
  const double var = 26.0 * 27 * 53 / 24 - (26.0 * 26 * 26 - 26) / 48;
  EXPECT_NEAR(*t.p, std::erfc((w - mean - 0.5) / std::sqrt(var) / std::sqrt(2.0)), 1e-14);
}

// P(median of a resample ≤ d_(j)) for n = 2k+1 distinct values: at least k+1 draws ≤ d_(j).
double ResampledMedianCdf(int n, int j) {
  const double q = static_cast<double>(j) / n;
  double p = 0;
  for (int m = (n + 1) / 2; m <= n; ++m) p += std::exp(std::lgamma(n + 1.0) - std::lgamma(m + 1.0) - std::lgamma(n - m + 1.0)) * std::pow(q, m) * std::pow(1 - q, n - m);
  return p;
}

TEST(PairedMath, BootstrapIntervalOfTheMedianMatchesTheResampledMedianDistribution) {
  // n = 25: the exact 2.5 % quantile is d_(8) (F(7) = 0.0096, F(8) = 0.0299), the 97.5 % one d_(18);
  // a 5 % / 95 % interval would give d_(9) and d_(17).
  for (const int n : {11, 25}) {
    std::vector<double> sorted;
    for (int i = 0; i < n; ++i) sorted.push_back(0.5 * i * i - 3);
    std::vector<double> d = sorted;
    std::shuffle(d.begin(), d.end(), std::mt19937(3));
    const auto iv = BootstrapMedianInterval(d, 10000, 1);
    const auto rank_of = [&](double v) {
      return static_cast<int>(std::find(sorted.begin(), sorted.end(), v) - sorted.begin()) + 1;
    };
    const int low = rank_of(iv.low), high = rank_of(iv.high);
    ASSERT_LE(low, n);
    ASSERT_LE(high, n);
    // The quantiles of the exact distribution, to the Monte Carlo error of 10000 resamples (σ ≤ 0.0017 here).
    const double tol = 0.004;
    EXPECT_GE(ResampledMedianCdf(n, low), 0.025 - tol) << n << ": " << low;
    EXPECT_LE(ResampledMedianCdf(n, low - 1), 0.025 + tol) << n << ": " << low;
    EXPECT_GE(ResampledMedianCdf(n, high), 0.975 - tol) << n << ": " << high;
    EXPECT_LE(ResampledMedianCdf(n, high - 1), 0.975 + tol) << n << ": " << high;
  }
  std::vector<double> sorted;
  for (int i = 0; i < 11; ++i) sorted.push_back(0.5 * i * i - 3);
  std::vector<double> d = sorted;
  std::shuffle(d.begin(), d.end(), std::mt19937(3));
  const auto iv = BootstrapMedianInterval(d, 10000, 1);
  // Seeded: the same numbers again; another seed may differ, but stays inside the data.
  const auto again = BootstrapMedianInterval(d, 10000, 1);
  EXPECT_EQ(again.low, iv.low);
  EXPECT_EQ(again.high, iv.high);
  const auto other = BootstrapMedianInterval(d, 10000, 99);
  EXPECT_GE(other.low, sorted.front());
  EXPECT_LE(other.high, sorted.back());
  // Equal differences: an interval of zero width.
  const auto flat = BootstrapMedianInterval({2, 2, 2, 2}, 1000, 1);
  EXPECT_EQ(flat.low, 2);
  EXPECT_EQ(flat.high, 2);
}

}  // namespace
}  // namespace gig::testing
