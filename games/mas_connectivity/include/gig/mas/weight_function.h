// Link weight as a function of squared distance: wᵢⱼ = f(‖xᵢ − xⱼ‖²), f
// decreasing (paper eq. wei). Implementations are plugins of kind "weight".
#pragma once

#include "gig/plugin_object.h"

namespace gig::mas {

inline constexpr const char* kWeightKind = "weight";

class GIG_API WeightFunction : public PluginObject {
 public:
  ~WeightFunction() override;
  // f(d) for squared distance d ≥ 0; never negative.
  virtual double Value(double squared_distance) const = 0;
  // f′(d), the derivative with respect to squared distance (paper eq. weight).
  virtual double Derivative(double squared_distance) const = 0;
};

}  // namespace gig::mas
