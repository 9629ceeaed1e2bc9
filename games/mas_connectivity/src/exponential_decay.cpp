// The paper's weight function (eq. wei, Fig. Aij): f(d) = δ^((c₁ − d)/(c₁ − c₂))
// of squared distance d (or, with `of: distance`, of distance). Optional: cap at 1 below c₁ (f(d) = 1 for d < c₁),
// cut-off beyond c₂ (f(d) = 0 for d > c₂). Both off by default, as the
// paper's figure shows neither.
#include "exponential_decay.h"

#include <cmath>

namespace gig::mas {

ExponentialDecay::ExponentialDecay(double delta, double c1, double c2, bool cap, bool cutoff,
                                   bool of_distance)
    : delta_(delta), c1_(c1), c2_(c2), cap_(cap), cutoff_(cutoff), of_distance_(of_distance),
      rate_(std::log(delta) / (c2 - c1)) {}

// The game hands every weight function squared distances z.
double ExponentialDecay::Value(double z) const {
  return ValueAt(of_distance_ ? std::sqrt(z) : z);
}

double ExponentialDecay::Derivative(double z) const {
  if (!of_distance_) return DerivativeAt(z);
  const double d = std::sqrt(z);
  return d > 0.0 ? DerivativeAt(d) / (2.0 * d) : 0.0;  // d f(√z)/dz
}

double ExponentialDecay::ValueAt(double d) const {
  if (cap_ && d < c1_) return 1.0;
  if (cutoff_ && d > c2_) return 0.0;
  return std::exp(rate_ * (d - c1_));
}

double ExponentialDecay::DerivativeAt(double d) const {
  if (cap_ && d < c1_) return 0.0;
  if (cutoff_ && d > c2_) return 0.0;
  return rate_ * std::exp(rate_ * (d - c1_));
}

}  // namespace gig::mas
