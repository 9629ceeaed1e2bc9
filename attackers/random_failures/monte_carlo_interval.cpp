#include "monte_carlo_interval.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gig/error.h"
#include "risk_measure.h"

namespace gig::mas {

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw Error("NormalQuantile: p must be in (0, 1)");
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double low = 0.02425;
  auto tail = [&](double q) {
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  double x;
  if (p < low) {
    x = tail(std::sqrt(-2.0 * std::log(p)));
  } else if (p <= 1.0 - low) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    x = -tail(std::sqrt(-2.0 * std::log1p(-p)));
  }
  // One Halley step on Φ(x) − p, Φ(x) = erfc(−x/√2)/2.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

namespace {

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The sample standard deviation (N − 1); 0 for fewer than two samples.
double StandardDeviation(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

Interval Normal(double estimate, double sd, std::size_t n, double confidence) {
  const double z = NormalQuantile(0.5 + confidence / 2.0);
  Interval i;
  i.standard_error = sd / std::sqrt(static_cast<double>(n));
  i.lower = estimate - z * i.standard_error;
  i.upper = estimate + z * i.standard_error;
  return i;
}

}  // namespace

Interval MeanInterval(const std::vector<double>& samples, double confidence) {
  if (samples.empty()) throw Error("MeanInterval: no samples");
  return Normal(Mean(samples), StandardDeviation(samples), samples.size(), confidence);
}

Interval QuantileInterval(const std::vector<double>& sorted, double alpha, double confidence,
                          double floor) {
  const std::size_t n = sorted.size();
  if (n == 0) throw Error("QuantileInterval: no samples");
  // pmf of B(n, α) in log space, then both tails summed from their ends.
  std::vector<double> pmf(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double kk = static_cast<double>(k), nn = static_cast<double>(n);
    double log_p = std::lgamma(nn + 1) - std::lgamma(kk + 1) - std::lgamma(nn - kk + 1);
    if (k > 0) log_p += kk * std::log(alpha);
    if (k < n) log_p += (nn - kk) * std::log1p(-alpha);
    pmf[k] = (alpha >= 1.0 && k < n) ? 0.0 : std::exp(log_p);
  }
  const double tail = (1.0 - confidence) / 2.0;
  // l: the largest with P(B ≤ l − 1) ≤ tail (l = 0: no lower order statistic).
  std::size_t l = 0;
  double below = 0.0;
  while (l < n && below + pmf[l] <= tail) below += pmf[l++];
  // u: the smallest with P(B ≥ u) ≤ tail (u = n + 1: none above).
  std::size_t u = n + 1;
  double above = 0.0;
  while (u > 1 && above + pmf[u - 1] <= tail) above += pmf[--u];
  Interval i;
  i.lower = l >= 1 ? sorted[l - 1] : floor;
  i.upper = u <= n ? sorted[u - 1] : std::numeric_limits<double>::infinity();
  return i;
}

Interval TailMeanInterval(const std::vector<double>& sorted, double alpha, double confidence,
                          double floor) {
  const std::size_t n = sorted.size();
  if (n == 0) throw Error("TailMeanInterval: no samples");
  const double epsilon = std::sqrt(std::log(2.0 / (1.0 - confidence)) / (2.0 * static_cast<double>(n)));
  const double share = 1.0 / static_cast<double>(n);
  // The samples' mass with `cut` taken off the bottom (from_bottom) or the top.
  auto trimmed = [&](double cut, bool from_bottom) {
    std::vector<WeightedValue> out;
    double left = cut;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = from_bottom ? k : n - 1 - k;
      const double removed = std::min(share, left);
      left -= removed;
      if (share - removed > 0.0) out.push_back({sorted[i], share - removed});
    }
    return out;
  };
  Interval i;
  // Lower end: ε more mass at the floor, ε less at the top (total 1).
  std::vector<WeightedValue> low = trimmed(std::min(epsilon, 1.0), /*from_bottom=*/false);
  low.insert(low.begin(), WeightedValue{floor, std::min(epsilon, 1.0)});
  i.lower = LowerTailMean(low, alpha);
  // Upper end: ε less at the bottom, that mass at +∞; the tail of mass α is
  // then within the rest unless α > 1 − ε.
  if (alpha > 1.0 - epsilon) {
    i.upper = std::numeric_limits<double>::infinity();
  } else {
    const std::vector<WeightedValue> high = trimmed(epsilon, /*from_bottom=*/true);
    i.upper = LowerTailMean(high, alpha / (1.0 - epsilon));
  }
  return i;
}

}  // namespace gig::mas
