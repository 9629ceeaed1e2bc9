// Confidence intervals for risk measures estimated from N independent,
// equally weighted samples:
//   - expectation: the sample mean ± z s/√N (central limit; s the sample
//     standard deviation, z the standard normal quantile of (1 + c)/2);
//   - α-quantile: the order statistics [X₍ₗ₎, X₍ᵤ₎] with l, u from the
//     binomial distribution B(N, α), each tail ≤ (1 − c)/2: distribution
//     free, and conservative when the distribution has atoms (λ₂ of a
//     finite set of patterns always does). An end beyond the samples is
//     `floor` below (λ₂ ≥ 0) and +∞ above;
//   - CVaR_α: the CVaR of the two distributions at the edges of the
//     Dvoretzky–Kiefer–Wolfowitz band of the empirical distribution function
//     (Massart's constant: sup |F̂ − F| ≤ ε = √(ln(2/(1 − c))/(2N)) with
//     probability ≥ c): ε of mass moved to `floor` for the lower end, ε
//     taken off the bottom for the upper end (+∞ when α > 1 − ε). Distribution
//     free, so it holds when the α-quantile sits on an atom or in a gap of
//     the distribution, where the normal interval of the plug-in estimate
//     fails (measured: 72 % coverage at a nominal 95 %, docs/model.md); wide
//     for a small α N.
#pragma once

#include <vector>

namespace gig::mas {

// The standard normal quantile Φ⁻¹(p), 0 < p < 1 (Acklam's rational
// approximation, refined by one Halley step on erfc: ~1e-15 relative).
double NormalQuantile(double p);

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
  double standard_error = 0.0;  // the mean's (0 for the distribution-free ones)
};

Interval MeanInterval(const std::vector<double>& samples, double confidence);
// `sorted`: the samples in ascending order.
Interval QuantileInterval(const std::vector<double>& sorted, double alpha, double confidence,
                          double floor);
// `sorted`: the samples in ascending order.
Interval TailMeanInterval(const std::vector<double>& sorted, double alpha, double confidence,
                          double floor);

}  // namespace gig::mas
