// gig's enumeration of extreme equilibria against lrsnash (exact rational
// arithmetic) on random integer bimatrix games up to 12×12, many of them
// degenerate (payoffs from ranges of 2 to 5 integers), both directions of set
// equality to 1e-9; and every Lemke–Howson end point is in lrsnash's set.
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>
#include <numeric>
#include <string>

#include "equilibrium_test_support.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/lemke_howson.h"
#include "gig/finite/pivoting_vertices.h"
#include "lrsnash_runner.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

using testing::LrsnashPath;
using testing::Nearest;
using testing::RunLrsnash;

constexpr double kTolerance = 1e-9;

struct RandomCase {
  int m, n;
  std::int64_t lo, hi;
  std::uint64_t seed;
};

// 64 games: every size from 2×2 to 8×8 in steps, small payoff ranges
// (degenerate games likely) and a wide one (generic games).
std::vector<RandomCase> Cases() {
  std::vector<RandomCase> cases;
  const std::vector<std::pair<int, int>> sizes{{2, 2}, {2, 3}, {3, 3}, {3, 5}, {4, 4},
                                               {5, 3}, {5, 6}, {6, 6}, {7, 5}, {8, 8},
                                               {8, 6}, {4, 8}, {1, 4}, {6, 1}, {7, 7},
                                               {3, 8}};
  const std::vector<std::pair<int, int>> ranges{{0, 1}, {-1, 1}, {0, 4}, {-50, 50}};
  std::uint64_t seed = 1;
  for (auto [m, n] : sizes)
    for (auto [lo, hi] : ranges) cases.push_back({m, n, lo, hi, seed++});
  return cases;
}

// A game is degenerate when some vertex of P or Q has more tight
// constraints (labels) than its dimension (the vertices by pivoting: the
// brute force takes seconds at 12×12; this only classifies the sample).
bool IsDegenerate(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const BestResponsePolytopes bp = MakeBestResponsePolytopes(a, b);
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  std::vector<int> labels(m + n);
  std::iota(labels.begin(), labels.end(), 0);
  for (const auto& [matrix, d] : {std::pair{Eigen::MatrixXd(bp.p_matrix.bottomRows(n)), m},
                                  std::pair{Eigen::MatrixXd(bp.q_matrix.topRows(m)), n}}) {
    const PivotedVertices v = EnumerateVerticesByPivoting(matrix, labels, m + n);
    for (std::size_t k = 0; k < v.labels.size(); ++k) {
      int count = 0;
      for (int w = 0; w < v.labels.words(); ++w) count += std::popcount(v.labels[k][w]);
      if (count > d) return true;
    }
  }
  return false;
}

struct ComparisonCounts {
  int equilibria = 0, lemke_howson_runs = 0;
  double max_difference = 0.0;
};

// gig's extreme equilibria equal lrsnash's (each within 1e-9 of one of the
// other, no duplicates, same count) and every Lemke–Howson run ends in that set.
ComparisonCounts ExpectEqualsLrsnash(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  ComparisonCounts counts;
  const std::vector<testing::LrsEquilibrium> truth = RunLrsnash(a, b);
  const std::vector<BimatrixEquilibrium> ours = EnumerateExtremeEquilibria(a, b);
  counts.equilibria = static_cast<int>(truth.size());
  // lrsnash prints each pair once: its set has no duplicates, nor has ours.
  for (std::size_t k = 0; k < ours.size(); ++k)
    for (std::size_t l = k + 1; l < ours.size(); ++l)
      EXPECT_GT(testing::PairDistance(ours[k].row, ours[k].column, ours[l].row, ours[l].column),
                kTolerance) << "gig lists a pair twice";
  for (const auto& t : truth) {
    const double d = Nearest(ours, t.row, t.column).second;
    EXPECT_LE(d, kTolerance) << "lrsnash's equilibrium x = " << t.row.transpose()
                             << ", y = " << t.column.transpose() << " is missing";
    if (d <= kTolerance) counts.max_difference = std::max(counts.max_difference, d);
  }
  for (const auto& e : ours) {
    const double d = Nearest(truth, e.row, e.column).second;
    EXPECT_LE(d, kTolerance) << "gig's x = " << e.row.transpose() << ", y = "
                             << e.column.transpose() << " is not in lrsnash's set";
  }
  EXPECT_EQ(ours.size(), truth.size());
  for (const LemkeHowsonResult& r : LemkeHowsonAllLabels(a, b)) {
    ++counts.lemke_howson_runs;
    const double d = Nearest(truth, r.equilibrium.row, r.equilibrium.column).second;
    EXPECT_LE(d, kTolerance) << "Lemke–Howson from label " << r.dropped_label << " ended at x = "
                             << r.equilibrium.row.transpose()
                             << ", y = " << r.equilibrium.column.transpose();
  }
  return counts;
}

TEST(FiniteLrsnashTest, LrsnashIsInstalled) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
}

TEST(FiniteLrsnashTest, EnumerationEqualsLrsnashAndLemkeHowsonEndsInIt) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  int games = 0, degenerate = 0, lrs_pairs = 0, lh_runs = 0;
  double max_difference = 0.0;
  for (const RandomCase& c : Cases()) {
    const NormalFormGame game = RandomIntegerGame({c.m, c.n}, c.lo, c.hi, c.seed);
    const Eigen::MatrixXd a = game.RowPayoffs(), b = game.ColumnPayoffs();
    const std::string name = std::to_string(c.m) + "×" + std::to_string(c.n) + " [" +
                             std::to_string(c.lo) + ", " + std::to_string(c.hi) + "] seed " +
                             std::to_string(c.seed);
    SCOPED_TRACE(name);
    const ComparisonCounts counts = ExpectEqualsLrsnash(a, b);
    ++games;
    degenerate += IsDegenerate(a, b);
    lrs_pairs += counts.equilibria;
    lh_runs += counts.lemke_howson_runs;
    max_difference = std::max(max_difference, counts.max_difference);
  }
  // The counts the documentation quotes (docs/finite.md), printed for the record.
  std::printf("lrsnash comparison: %d games, %d degenerate, %d extreme equilibria, "
              "%d Lemke-Howson runs, max difference %.3g\n",
              games, degenerate, lrs_pairs, lh_runs, max_difference);
  // The sample must exercise degenerate games, or the comparison proves less than it says.
  EXPECT_GE(degenerate, games / 3);
}

// Games degenerate by construction: constant payoffs (every profile an
// equilibrium), the 4×4 identity coordination game (one equilibrium per
// nonempty set of actions: 15), duplicated rows and columns, a zero-sum game
// with payoffs in {−1, 0, 1}, and rock-paper-scissors.
TEST(FiniteLrsnashTest, StructuredDegenerateGamesEqualLrsnash) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  const Eigen::MatrixXd constant = Eigen::MatrixXd::Constant(3, 4, 2.0);
  EXPECT_EQ(ExpectEqualsLrsnash(constant, constant).equilibria, 12);  // the pure profiles
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(4, 4);
  EXPECT_EQ(ExpectEqualsLrsnash(identity, identity).equilibria, 15);
  Eigen::MatrixXd dup_a(3, 3), dup_b(3, 3);
  dup_a << 1, 3, 3, 1, 3, 3, 2, 0, 0;  // rows 0 and 1 equal for the row player
  dup_b << 2, 1, 1, 2, 1, 1, 0, 3, 3;  // columns 1 and 2 equal for the column player
  ExpectEqualsLrsnash(dup_a, dup_b);
  const NormalFormGame zero_sum = RandomZeroSumGame({5, 5}, -1, 1, 77);
  ExpectEqualsLrsnash(zero_sum.RowPayoffs(), zero_sum.ColumnPayoffs());
  Eigen::MatrixXd rps(3, 3);
  rps << 0, -1, 1, 1, 0, -1, -1, 1, 0;
  EXPECT_EQ(ExpectEqualsLrsnash(rps, -rps).equilibria, 1);
}

// The sizes the pivoting enumeration was made for (docs/performance.md,
// "Finite games: all equilibria against lrsnash"): 10×10 and 12×12 games,
// payoffs from [1, 9] (gig's generator's default range: degenerate) and
// [−1000, 1000], equal lrsnash's.
TEST(FiniteLrsnashTest, TenAndTwelveActionsEqualLrsnash) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  int degenerate = 0;
  for (const RandomCase& c : std::vector<RandomCase>{{10, 10, 1, 9, 11},
                                                     {10, 10, -1000, 1000, 12},
                                                     {12, 12, 1, 9, 13},
                                                     {12, 10, -1000, 1000, 14}}) {
    SCOPED_TRACE(std::to_string(c.m) + "×" + std::to_string(c.n) + " seed " + std::to_string(c.seed));
    const NormalFormGame game = RandomIntegerGame({c.m, c.n}, c.lo, c.hi, c.seed);
    EXPECT_GT(ExpectEqualsLrsnash(game.RowPayoffs(), game.ColumnPayoffs()).equilibria, 0);
    degenerate += IsDegenerate(game.RowPayoffs(), game.ColumnPayoffs());
  }
  EXPECT_GE(degenerate, 1) << "the sample must hold a degenerate game";
}

// More than 64 actions in all (labels are no longer one 64-bit word): 2 × 70
// and 1 × 66 games, payoffs from [0, 4] (degenerate), equal lrsnash's.
TEST(FiniteLrsnashTest, MoreThanSixtyFourActionsEqualLrsnash) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  for (const auto& [m, n] : std::vector<std::pair<int, int>>{{2, 70}, {1, 66}}) {
    SCOPED_TRACE(std::to_string(m) + "×" + std::to_string(n));
    const NormalFormGame game = RandomIntegerGame({m, n}, 0, 4, 5);
    EXPECT_GT(ExpectEqualsLrsnash(game.RowPayoffs(), game.ColumnPayoffs()).equilibria, 0);
  }
}

}  // namespace
}  // namespace gig::finite
