#include "risk_measure.h"

#include <algorithm>
#include <numeric>

#include "gig/error.h"

namespace gig::mas {

const char* ToString(RiskMeasure measure) {
  switch (measure) {
    case RiskMeasure::kExpected:
      return "expected";
    case RiskMeasure::kQuantile:
      return "quantile";
    case RiskMeasure::kCvar:
      return "cvar";
  }
  return "";
}

namespace {
double TotalWeight(const std::vector<WeightedValue>& outcomes) {
  double total = 0.0;
  for (const WeightedValue& o : outcomes) total += o.weight;
  if (!(total > 0.0)) throw Error("a risk measure of outcomes whose weights sum to 0");
  return total;
}
void CheckAlpha(double alpha) {
  if (!(alpha > 0.0 && alpha <= 1.0)) throw Error("a risk measure's α must be in (0, 1]");
}
}  // namespace

double Expectation(const std::vector<WeightedValue>& outcomes) {
  const double total = TotalWeight(outcomes);
  double sum = 0.0;
  for (const WeightedValue& o : outcomes) sum += o.weight * o.value;
  return sum / total;
}

std::vector<std::size_t> AscendingOrder(const std::vector<WeightedValue>& outcomes) {
  std::vector<std::size_t> order(outcomes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return outcomes[a].value < outcomes[b].value;
  });
  return order;
}

std::size_t QuantileIndex(const std::vector<WeightedValue>& outcomes, double alpha) {
  CheckAlpha(alpha);
  const double target = alpha * TotalWeight(outcomes);
  const std::vector<std::size_t> order = AscendingOrder(outcomes);
  double cumulated = 0.0;
  for (std::size_t i : order) {
    if (outcomes[i].weight <= 0.0) continue;
    cumulated += outcomes[i].weight;
    if (cumulated >= target) return i;
  }
  // Rounding left the sum a little short of the total (α = 1): the largest.
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (outcomes[*it].weight > 0.0) return *it;
  return order.back();
}

double LowerTailMean(const std::vector<WeightedValue>& outcomes, double alpha) {
  CheckAlpha(alpha);
  const double target = alpha * TotalWeight(outcomes);
  double taken = 0.0, sum = 0.0;
  for (std::size_t i : AscendingOrder(outcomes)) {
    if (taken >= target) break;
    const double part = std::min(outcomes[i].weight, target - taken);
    if (part <= 0.0) continue;
    taken += part;
    sum += part * outcomes[i].value;
  }
  return sum / taken;
}

}  // namespace gig::mas
