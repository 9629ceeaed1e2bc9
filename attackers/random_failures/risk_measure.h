// Risk measures of a discrete distribution of values, given as weighted
// outcomes (weights ≥ 0, normalised by their sum): the expectation, the lower
// α-quantile and the lower-tail CVaR. The tail is the LOW end: a low λ₂ is
// what a network's operator fears.
//
//   quantile_α = inf { x : P(X ≤ x) ≥ α }            (value at risk)
//   CVaR_α     = (1/α) ∫₀^α quantile_u du             (mean of the worst α)
// i.e. outcomes sorted ascending, each taken whole while the probability
// taken stays ≤ α, the one that crosses α taken in part.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gig::mas {

enum class RiskMeasure { kExpected, kQuantile, kCvar };
const char* ToString(RiskMeasure measure);  // "expected", "quantile", "cvar"

struct WeightedValue {
  double value = 0.0;
  double weight = 0.0;
};

double Expectation(const std::vector<WeightedValue>& outcomes);

// The order in which outcomes are taken from the low tail: by value, ties
// by position (stable). Indices into `outcomes`.
std::vector<std::size_t> AscendingOrder(const std::vector<WeightedValue>& outcomes);

// The index of the outcome at the α-quantile (0 < α ≤ 1): the first in
// AscendingOrder at which the cumulated weight reaches α · total.
std::size_t QuantileIndex(const std::vector<WeightedValue>& outcomes, double alpha);

// CVaR_α (0 < α ≤ 1); α = 1 gives the expectation.
double LowerTailMean(const std::vector<WeightedValue>& outcomes, double alpha);

}  // namespace gig::mas
