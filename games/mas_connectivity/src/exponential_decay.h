// See exponential_decay.cpp.
#pragma once

#include "gig/mas/weight_function.h"

namespace gig::mas {

class ExponentialDecay : public WeightFunction {
 public:
  ExponentialDecay(double delta, double c1, double c2, bool cap, bool cutoff);
  double Value(double squared_distance) const override;
  double Derivative(double squared_distance) const override;

 private:
  double delta_, c1_, c2_;
  bool cap_, cutoff_;
  double rate_;  // ln δ / (c₂ − c₁) < 0: f(d) = exp(rate (d − c₁))
};

}  // namespace gig::mas
