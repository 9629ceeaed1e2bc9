// Pure best replies with a tie tolerance shared by the finite plugins: two
// action values closer than kTieTolerance times the player's payoff range
// (max − min of its table; when constant its magnitude, 1 when all 0) are a
// tie, so that a commitment the LP solver found to 1e-16 still leaves the
// follower indifferent, whatever the payoffs' scale.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/finite/normal_form.h"

namespace gig::finite {

inline constexpr double kTieTolerance = 1e-9;

// max − min of `player`'s payoffs (all equal: their magnitude, or 1 when 0).
double PayoffRange(const NormalFormGame& game, int player);

// The actions whose value is within the tie tolerance of the best, in
// increasing order (never empty for a nonempty `values`).
std::vector<int> BestReplies(const Eigen::VectorXd& values, double payoff_range);

// The action of `candidates` that `favoured_values` rates highest, the
// lowest index among equals (within the tolerance of `favoured_range`).
int Favoured(const std::vector<int>& candidates, const Eigen::VectorXd& favoured_values,
             double favoured_range);

}  // namespace gig::finite
