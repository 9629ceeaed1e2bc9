// Independent truths for the paired statistics, written without the code
// under test: the Student-t quantile from the closed-form t distribution of
// integer degrees of freedom (Abramowitz & Stegun 26.7.3 and 26.7.4) by
// bisection, mid-ranks by their definition, and the Wilcoxon signed-rank
// p-value by enumerating every sign assignment.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace gig::testing {

// A(t|ν) = P(|T| < t) for T Student-t with ν degrees of freedom (A&S 26.7.3, 26.7.4).
inline double TwoSidedTMass(double t, int nu) {
  const double theta = std::atan(t / std::sqrt(static_cast<double>(nu)));
  const double s = std::sin(theta), c = std::cos(theta);
  const double pi = std::acos(-1.0);
  if (nu % 2 == 1) {
    if (nu == 1) return 2 * theta / pi;
    double term = c, sum = c;  // cos θ + (2/3) cos³θ + (2·4)/(3·5) cos⁵θ + ...
    for (int k = 1; k <= (nu - 3) / 2; ++k) {
      term *= (2.0 * k) / (2.0 * k + 1) * c * c;
      sum += term;
    }
    return 2 / pi * (theta + s * sum);
  }
  double term = 1, sum = 1;  // 1 + (1/2) cos²θ + (1·3)/(2·4) cos⁴θ + ...
  for (int k = 1; k <= (nu - 2) / 2; ++k) {
    term *= (2.0 * k - 1) / (2.0 * k) * c * c;
    sum += term;
  }
  return s * sum;
}

// t with P(T ≤ t) = 0.975, i.e. A(t|ν) = 0.95, by bisection.
inline double TQuantile975ByBisection(int nu) {
  double low = 0, high = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double mid = (low + high) / 2;
    (TwoSidedTMass(mid, nu) < 0.95 ? low : high) = mid;
  }
  return (low + high) / 2;
}

// The mid-rank of each |d| among all |d|: 1 + #(smaller) + (#(equal) − 1)/2.
inline std::vector<double> MidRanksByDefinition(const std::vector<double>& abs_d) {
  std::vector<double> rank;
  for (double x : abs_d) {
    double smaller = 0, equal = 0;
    for (double y : abs_d) {
      smaller += y < x ? 1 : 0;
      equal += y == x ? 1 : 0;
    }
    rank.push_back(1 + smaller + (equal - 1) / 2);
  }
  return rank;
}

struct WilcoxonTruth {
  std::size_t n = 0;  // non-zero differences
  double w_plus = 0;
  double p = -1;      // -1: none (every difference zero)
};

// Two-sided p = min(1, 2·min(P(W ≤ w), P(W ≥ w))) over the 2^n equally likely
// sign assignments of the mid-ranks of the non-zero |d|.
inline WilcoxonTruth WilcoxonByEnumeration(const std::vector<double>& d) {
  std::vector<double> abs_d;
  std::vector<bool> positive;
  for (double x : d)
    if (x != 0) {
      abs_d.push_back(std::fabs(x));
      positive.push_back(x > 0);
    }
  WilcoxonTruth out;
  out.n = abs_d.size();
  if (out.n == 0) return out;
  const std::vector<double> rank = MidRanksByDefinition(abs_d);
  for (std::size_t i = 0; i < out.n; ++i) out.w_plus += positive[i] ? rank[i] : 0;
  double le = 0, ge = 0;
  const std::uint64_t all = std::uint64_t{1} << out.n;
  for (std::uint64_t mask = 0; mask < all; ++mask) {
    double w = 0;  // sums of half-integers: exact in a double
    for (std::size_t i = 0; i < out.n; ++i) w += (mask >> i) & 1 ? rank[i] : 0;
    le += w <= out.w_plus ? 1 : 0;
    ge += w >= out.w_plus ? 1 : 0;
  }
  out.p = std::min(1.0, 2 * std::min(le, ge) / static_cast<double>(all));
  return out;
}

}  // namespace gig::testing
