#include "paired_math.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace gig::sweep {

double Median(std::vector<double> xs) {
  const std::size_t h = xs.size() / 2;
  std::nth_element(xs.begin(), xs.begin() + h, xs.end());
  const double upper = xs[h];
  if (xs.size() % 2) return upper;
  return (*std::max_element(xs.begin(), xs.begin() + h) + upper) / 2;
}

namespace {

// Twice the mid-ranks of |d| (integers, so that the exact distribution is a
// table over integer sums), and Σ(t³ − t) over the groups of tied |d|.
struct Ranks {
  std::vector<long> twice;
  double tie_sum = 0;
  bool tied = false;
};

Ranks MidRanks(const std::vector<double>& abs_d) {
  const std::size_t n = abs_d.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return abs_d[x] < abs_d[y]; });
  Ranks r;
  r.twice.assign(n, 0);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && abs_d[order[j + 1]] == abs_d[order[i]]) ++j;
    // Ranks i+1 … j+1 share their mean (i+1 + j+1)/2; twice it is i + j + 2.
    for (std::size_t k = i; k <= j; ++k) r.twice[order[k]] = static_cast<long>(i + j + 2);
    const double t = static_cast<double>(j - i + 1);
    if (j > i) r.tied = true;
    r.tie_sum += t * t * t - t;
    i = j + 1;
  }
  return r;
}

}  // namespace

WilcoxonResult WilcoxonSignedRank(const std::vector<double>& d) {
  std::vector<double> abs_d;
  std::vector<bool> positive;
  for (double x : d)
    if (x != 0) {
      abs_d.push_back(std::fabs(x));
      positive.push_back(x > 0);
    }
  WilcoxonResult out;
  out.n = abs_d.size();
  if (out.n == 0) {
    out.method = "none: every difference is zero";
    return out;
  }
  const Ranks ranks = MidRanks(abs_d);
  long w2 = 0;  // twice W+
  for (std::size_t i = 0; i < out.n; ++i)
    if (positive[i]) w2 += ranks.twice[i];
  out.w_plus = static_cast<double>(w2) / 2;
  const double n = static_cast<double>(out.n);
  if (out.n <= kWilcoxonExactMax) {
    // count[s]: the sign assignments whose positive ranks sum to s/2 (at most 2^25, exact in a double).
    long total = 0;
    for (long t : ranks.twice) total += t;
    std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
    count[0] = 1;
    long reach = 0;
    for (long t : ranks.twice) {
      reach += t;
      for (long s = reach; s >= t; --s) count[s] += count[s - t];
    }
    double le = 0, ge = 0;
    for (long s = 0; s <= total; ++s) {
      if (s <= w2) le += count[s];
      if (s >= w2) ge += count[s];
    }
    const double all = std::ldexp(1.0, static_cast<int>(out.n));
    out.p = std::min(1.0, 2 * std::min(le, ge) / all);
    out.method = ranks.tied ? "exact (mid-ranks)" : "exact";
    return out;
  }
  const double mean = n * (n + 1) / 4;
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - ranks.tie_sum / 48;
  const double z0 = out.w_plus - mean;
  const double correction = z0 > 0 ? 0.5 : z0 < 0 ? -0.5 : 0.0;
  const double z = (z0 - correction) / std::sqrt(variance);
  out.p = std::min(1.0, std::erfc(std::fabs(z) / std::sqrt(2.0)));
  out.method = "normal approximation (tie and continuity corrected)";
  return out;
}

Interval BootstrapMedianInterval(const std::vector<double>& d, int resamples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::size_t n = d.size();
  std::vector<double> sample(n), medians(static_cast<std::size_t>(resamples));
  for (double& m : medians) {
    for (double& s : sample) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      s = d[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
    }
    m = Median(sample);
  }
  std::sort(medians.begin(), medians.end());
  const auto rank = [&](double q) {
    const auto r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(resamples) - 1e-9));
    return medians[std::clamp<std::size_t>(r, 1, medians.size()) - 1];
  };
  return {rank(0.025), rank(0.975)};
}

}  // namespace gig::sweep
