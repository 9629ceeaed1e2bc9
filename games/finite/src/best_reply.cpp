#include "gig/finite/best_reply.h"

#include <algorithm>
#include <cmath>

namespace gig::finite {

double PayoffRange(const NormalFormGame& game, int player) {
  const std::vector<double>& t = game.payoff_table(player);
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  if (*hi > *lo) return *hi - *lo;
  // Constant: its size, so that rounding in expected values still ties.
  const double size = std::max(std::abs(*lo), std::abs(*hi));
  return size > 0.0 ? size : 1.0;
}

std::vector<int> BestReplies(const Eigen::VectorXd& values, double payoff_range) {
  const double best = values.maxCoeff();
  std::vector<int> replies;
  for (int a = 0; a < values.size(); ++a)
    if (values[a] >= best - kTieTolerance * payoff_range) replies.push_back(a);
  return replies;
}

int Favoured(const std::vector<int>& candidates, const Eigen::VectorXd& favoured_values,
             double favoured_range) {
  Eigen::VectorXd among(static_cast<Eigen::Index>(candidates.size()));
  for (std::size_t k = 0; k < candidates.size(); ++k) among[k] = favoured_values[candidates[k]];
  return candidates[BestReplies(among, favoured_range).front()];
}

}  // namespace gig::finite
