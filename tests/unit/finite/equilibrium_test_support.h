// Shared checks for the equilibrium tests: whether a mixed pair is in a set
// of pairs, to a tolerance in every coordinate.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace gig::finite::testing {

// max over coordinates of |x − x'| and |y − y'|.
inline double PairDistance(const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& x2, const Eigen::VectorXd& y2) {
  return std::max((x - x2).cwiseAbs().maxCoeff(), (y - y2).cwiseAbs().maxCoeff());
}

// The index of the nearest pair of `set` to (x, y) and its distance
// (-1 and +inf for an empty set). Pairs are anything with .row and .column.
template <typename Pair>
std::pair<int, double> Nearest(const std::vector<Pair>& set, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& y) {
  int best = -1;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < set.size(); ++k) {
    const double dk = PairDistance(set[k].row, set[k].column, x, y);
    if (dk < d) {
      d = dk;
      best = static_cast<int>(k);
    }
  }
  return {best, d};
}

}  // namespace gig::finite::testing
