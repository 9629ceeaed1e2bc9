#include "gig/finite/normal_form.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "gig/error.h"
#include "gig/params.h"

namespace gig::finite {

std::string PayoffProblem(double v) {
  if (!std::isfinite(v)) return "is not a finite number";
  if (std::abs(v) > kMaxPayoff)
    return "is " + detail::ShortestDouble(v) + ", beyond ±1e150 (larger payoffs could overflow "
           "the arithmetic: rescale them)";
  return "";
}

std::string PayoffRangeProblem(double lo, double hi) {
  const double range = hi - lo;
  if (range > 0.0 && range < kMinPayoffRange)
    return "differ by at most " + detail::ShortestDouble(range) +
           ", less than 1e-150 (so small a difference would be lost to rounding: rescale them)";
  return "";
}

std::size_t CountProfiles(const std::vector<int>& action_counts) {
  if (action_counts.empty()) throw Error("normal-form game: at least one player is needed");
  std::size_t count = 1;
  for (std::size_t p = 0; p < action_counts.size(); ++p) {
    const int k = action_counts[p];
    if (k < 1)
      throw Error("normal-form game: player " + std::to_string(p) + " has " + std::to_string(k) +
                  " actions; at least 1 is needed");
    // Checked before multiplying, so that the product cannot overflow.
    if (count > kMaxProfiles / static_cast<std::size_t>(k))
      throw Error("normal-form game: more than " + std::to_string(kMaxProfiles) +
                  " pure profiles (the payoff tables are dense)");
    count *= static_cast<std::size_t>(k);
  }
  return count;
}

NormalFormGame::NormalFormGame(std::vector<int> action_counts,
                               std::vector<std::vector<double>> payoffs)
    : action_counts_(std::move(action_counts)), payoffs_(std::move(payoffs)) {
  num_profiles_ = CountProfiles(action_counts_);
  if (payoffs_.size() != action_counts_.size())
    throw Error("normal-form game: " + std::to_string(payoffs_.size()) + " payoff tables for " +
                std::to_string(action_counts_.size()) + " players");
  for (std::size_t p = 0; p < payoffs_.size(); ++p) {
    if (payoffs_[p].size() != num_profiles_)
      throw Error("normal-form game: player " + std::to_string(p) + "'s table has " +
                  std::to_string(payoffs_[p].size()) + " entries, expected " +
                  std::to_string(num_profiles_));
    for (std::size_t k = 0; k < num_profiles_; ++k)
      if (const std::string problem = PayoffProblem(payoffs_[p][k]); !problem.empty())
        throw Error("normal-form game: player " + std::to_string(p) + "'s payoff at profile " +
                    std::to_string(k) + " " + problem);
    const auto [lo, hi] = std::minmax_element(payoffs_[p].begin(), payoffs_[p].end());
    if (const std::string problem = PayoffRangeProblem(*lo, *hi); !problem.empty())
      throw Error("normal-form game: player " + std::to_string(p) + "'s payoffs " + problem);
  }
}

void ValidateBimatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
  if (a.rows() < 1 || a.cols() < 1)
    throw Error(std::string(what) + ": the payoff matrices are empty");
  if (a.rows() != b.rows() || a.cols() != b.cols())
    throw Error(std::string(what) + ": A is " + std::to_string(a.rows()) + "×" +
                std::to_string(a.cols()) + " but B is " + std::to_string(b.rows()) + "×" +
                std::to_string(b.cols()));
  for (const Eigen::MatrixXd* m : {&a, &b}) {
    const char* player = m == &a ? "the row player's" : "the column player's";
    for (Eigen::Index j = 0; j < m->cols(); ++j)
      for (Eigen::Index i = 0; i < m->rows(); ++i)
        if (const std::string problem = PayoffProblem((*m)(i, j)); !problem.empty())
          throw Error(std::string(what) + ": " + player + " payoff at (" + std::to_string(i) +
                      ", " + std::to_string(j) + ") " + problem);
    if (const std::string problem = PayoffRangeProblem(m->minCoeff(), m->maxCoeff());
        !problem.empty())
      throw Error(std::string(what) + ": " + player + " payoffs " + problem);
  }
}

NormalFormGame NormalFormGame::Bimatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  ValidateBimatrix(a, b, "bimatrix game");
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  std::vector<std::vector<double>> tables(2, std::vector<double>(std::size_t(m) * n));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      tables[0][std::size_t(i) * n + j] = a(i, j);
      tables[1][std::size_t(i) * n + j] = b(i, j);
    }
  return NormalFormGame({m, n}, std::move(tables));
}

std::size_t NormalFormGame::FlatIndex(const std::vector<int>& profile) const {
  if (profile.size() != action_counts_.size())
    throw Error("normal-form game: a profile of " + std::to_string(profile.size()) +
                " actions for " + std::to_string(action_counts_.size()) + " players");
  std::size_t index = 0;
  for (std::size_t p = 0; p < profile.size(); ++p) {
    if (profile[p] < 0 || profile[p] >= action_counts_[p])
      throw Error("normal-form game: player " + std::to_string(p) + " has no action " +
                  std::to_string(profile[p]));
    index = index * action_counts_[p] + profile[p];
  }
  return index;
}

std::vector<int> NormalFormGame::Profile(std::size_t flat_index) const {
  std::vector<int> profile(action_counts_.size());
  for (std::size_t p = action_counts_.size(); p-- > 0;) {
    profile[p] = static_cast<int>(flat_index % action_counts_[p]);
    flat_index /= action_counts_[p];
  }
  return profile;
}

namespace {
Eigen::MatrixXd Table(const NormalFormGame& game, int player) {
  if (!game.is_bimatrix())
    throw Error("normal-form game: a bimatrix view of a " + std::to_string(game.num_players()) +
                "-player game");
  const int m = game.num_actions(0), n = game.num_actions(1);
  Eigen::MatrixXd t(m, n);
  const std::vector<double>& table = game.payoff_table(player);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) t(i, j) = table[std::size_t(i) * n + j];
  return t;
}
}  // namespace

Eigen::MatrixXd NormalFormGame::RowPayoffs() const { return Table(*this, 0); }
Eigen::MatrixXd NormalFormGame::ColumnPayoffs() const { return Table(*this, 1); }

}  // namespace gig::finite
