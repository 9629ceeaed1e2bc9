// The separable bounds' best completion: a sort of the terms beyond a position.
#pragma once

#include <limits>
#include <queue>
#include <vector>

namespace gig::mas {

// out[p] = the sum of the `count` smallest v[q], q > p, for p ≥ first (∞
// when there are fewer than `count`; 0 when count is 0).
inline std::vector<double> SmallestSumsBeyond(const std::vector<double>& v, int first, int count) {
  const int m = static_cast<int>(v.size());
  std::vector<double> out(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
  std::priority_queue<double> smallest;  // max-heap of the `count` smallest seen
  double sum = 0.0;
  for (int p = m - 1; p >= first; --p) {
    if (static_cast<int>(smallest.size()) == count) out[static_cast<std::size_t>(p)] = sum;
    smallest.push(v[static_cast<std::size_t>(p)]);
    sum += v[static_cast<std::size_t>(p)];
    if (static_cast<int>(smallest.size()) > count) {
      sum -= smallest.top();
      smallest.pop();
    }
  }
  return out;
}

}  // namespace gig::mas
