// gig::finite::NormalFormGame: an N-player game in normal form, one dense
// payoff table per player. A pure profile (one action per player) is stored
// at a flat index, player 0's action most significant (row-major), so that a
// bimatrix game's table is its matrix read row by row.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <string>
#include <vector>

namespace gig::finite {

// Largest number of pure profiles a game may have (the payoff tables are
// dense: N doubles per profile). Larger games are refused, not truncated.
inline constexpr std::size_t kMaxProfiles = std::size_t{1} << 24;

// Payoffs are at most kMaxPayoff in magnitude, and a player's payoffs that
// are not all equal differ somewhere by at least kMinPayoffRange: then every
// sum, difference and expectation the algorithms form stays far inside the
// normal range of doubles (1e-308 .. 1e308), and every tolerance, relative
// to the payoffs' scale, means the same at every scale in between.
inline constexpr double kMaxPayoff = 1e150;
inline constexpr double kMinPayoffRange = 1e-150;

// Why payoff v cannot be used ("" when it can): not finite, or beyond ±kMaxPayoff.
std::string PayoffProblem(double v);
// Why a player's payoffs from lo to hi cannot be used ("" when they can):
// they differ, but by less than kMinPayoffRange.
std::string PayoffRangeProblem(double lo, double hi);

// The number of pure profiles of a game with these action counts; throws
// gig::Error unless there is a player, every count is ≥ 1 and the product is
// at most kMaxProfiles.
std::size_t CountProfiles(const std::vector<int>& action_counts);

class NormalFormGame {
 public:
  // payoffs[p][k]: player p's payoff at the profile of flat index k. Throws
  // gig::Error unless there is at least one player, every action count is
  // ≥ 1, the profiles number at most kMaxProfiles, every table has one entry
  // per profile and every payoff is usable (PayoffProblem, PayoffRangeProblem).
  NormalFormGame(std::vector<int> action_counts, std::vector<std::vector<double>> payoffs);

  // The two-player game where the row player gets a(i, j) and the column
  // player b(i, j). Same checks; a and b must have the same shape.
  static NormalFormGame Bimatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

  int num_players() const { return static_cast<int>(action_counts_.size()); }
  int num_actions(int player) const { return action_counts_.at(player); }
  const std::vector<int>& action_counts() const { return action_counts_; }
  std::size_t num_profiles() const { return num_profiles_; }

  // The flat index of `profile` (one action per player); throws gig::Error
  // when it has the wrong length or an action out of range.
  std::size_t FlatIndex(const std::vector<int>& profile) const;
  // The inverse of FlatIndex.
  std::vector<int> Profile(std::size_t flat_index) const;

  double payoff(int player, const std::vector<int>& profile) const {
    return payoffs_.at(player)[FlatIndex(profile)];
  }
  // Player p's table, indexed by flat profile index.
  const std::vector<double>& payoff_table(int player) const { return payoffs_.at(player); }

  bool is_bimatrix() const { return num_players() == 2; }
  // A and B of a two-player game (throw gig::Error for N ≠ 2).
  Eigen::MatrixXd RowPayoffs() const;
  Eigen::MatrixXd ColumnPayoffs() const;

 private:
  std::vector<int> action_counts_;
  std::size_t num_profiles_ = 1;
  std::vector<std::vector<double>> payoffs_;
};

// Throws gig::Error naming `what` unless a and b are nonempty, of one shape,
// with usable entries (as NormalFormGame): the checks every bimatrix
// algorithm starts with.
void ValidateBimatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what);

}  // namespace gig::finite
