// See exponential_decay.cpp.
#pragma once

#include "gig/mas/weight_function.h"

namespace gig::mas {

class ExponentialDecay : public WeightFunction {
 public:
  // of_distance: the argument of f is the distance ‖xᵢ − xⱼ‖ instead of its
  // square (a documented variant reading of the paper; see docs/model.md).
  ExponentialDecay(double delta, double c1, double c2, bool cap, bool cutoff,
                   bool of_distance = false);
  double Value(double squared_distance) const override;
  double Derivative(double squared_distance) const override;

 private:
  double delta_, c1_, c2_;
  bool cap_, cutoff_, of_distance_;
  double ValueAt(double d) const;       // f(d) of its own argument
  double DerivativeAt(double d) const;  // f′(d)
  double rate_;  // ln δ / (c₂ − c₁) < 0: f(d) = exp(rate (d − c₁))
};

}  // namespace gig::mas
