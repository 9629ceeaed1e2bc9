// The finite algorithms do not depend on the payoffs' scale: for games
// multiplied by 10ᵏ, k = −12..12, the extreme equilibria are lrsnash's on the
// unscaled game (lrsnash: exact rational arithmetic), every Lemke–Howson run
// ends at an equilibrium of the scaled game and at the same point as on the
// unscaled one, and the strong Stackelberg commitment is the same strategy
// with its value multiplied by exactly 10ᵏ (relative 1e-9).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "equilibrium_test_support.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/lemke_howson.h"
#include "gig/finite/security_game.h"
#include "gig/finite/stackelberg_commitment.h"
#include "gig/finite/textbook_games.h"
#include "lrsnash_runner.h"
#include "sdp_solvers.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

using testing::LrsnashPath;
using testing::Nearest;
using testing::RunLrsnash;

constexpr double kTolerance = 1e-9;

struct NamedBimatrix {
  std::string name;
  Eigen::MatrixXd a, b;
};

// Matching pennies, a degenerate game (rows 0 and 1 equal for the row
// player, columns 1 and 2 for the column player) and random integer games,
// one of them degenerate by its small range.
std::vector<NamedBimatrix> Games() {
  std::vector<NamedBimatrix> games;
  const NormalFormGame pennies = MatchingPennies();
  games.push_back({"matching pennies", pennies.RowPayoffs(), pennies.ColumnPayoffs()});
  Eigen::MatrixXd dup_a(3, 3), dup_b(3, 3);
  dup_a << 1, 3, 3, 1, 3, 3, 2, 0, 0;
  dup_b << 2, 1, 1, 2, 1, 1, 0, 3, 3;
  games.push_back({"duplicated rows and columns", dup_a, dup_b});
  for (const auto& [m, n, lo, hi, seed] :
       std::vector<std::tuple<int, int, int, int, int>>{{3, 3, -50, 50, 3}, {4, 3, 0, 2, 8},
                                                        {4, 4, -9, 9, 21}}) {
    const NormalFormGame g = RandomIntegerGame({m, n}, lo, hi, static_cast<std::uint64_t>(seed));
    games.push_back({std::to_string(m) + "×" + std::to_string(n) + " random seed " +
                         std::to_string(seed),
                     g.RowPayoffs(), g.ColumnPayoffs()});
  }
  return games;
}

// The largest gain a player has from deviating from (x, y) in (A, B).
double LargestGain(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::VectorXd& x,
                   const Eigen::VectorXd& y) {
  const Eigen::VectorXd row = a * y;
  const Eigen::RowVectorXd column = x.transpose() * b;
  return std::max(row.maxCoeff() - x.dot(row), column.maxCoeff() - column.dot(y));
}

TEST(FinitePayoffScaleTest, EquilibriaAndLemkeHowsonAreTheSameAtEveryScale) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  for (const NamedBimatrix& g : Games()) {
    SCOPED_TRACE(g.name);
    const std::vector<testing::LrsEquilibrium> truth = RunLrsnash(g.a, g.b);
    const std::vector<LemkeHowsonResult> unscaled = LemkeHowsonAllLabels(g.a, g.b);
    const double range = std::max(g.a.maxCoeff() - g.a.minCoeff(), g.b.maxCoeff() - g.b.minCoeff());
    for (int k = -12; k <= 12; ++k) {
      SCOPED_TRACE("payoffs × 1e" + std::to_string(k));
      const double s = std::pow(10.0, k);
      const Eigen::MatrixXd a = s * g.a, b = s * g.b;
      const std::vector<BimatrixEquilibrium> ours = EnumerateExtremeEquilibria(a, b);
      EXPECT_EQ(ours.size(), truth.size());
      for (const auto& t : truth)
        EXPECT_LE(Nearest(ours, t.row, t.column).second, kTolerance)
            << "lrsnash's x = " << t.row.transpose() << ", y = " << t.column.transpose()
            << " is missing";
      for (const BimatrixEquilibrium& e : ours) {
        EXPECT_LE(Nearest(truth, e.row, e.column).second, kTolerance)
            << "x = " << e.row.transpose() << ", y = " << e.column.transpose()
            << " is not in lrsnash's set";
        EXPECT_NEAR(e.row_payoff, e.row.dot(a * e.column), 1e-12 * s * range);
      }
      const std::vector<LemkeHowsonResult> runs = LemkeHowsonAllLabels(a, b);
      ASSERT_EQ(runs.size(), unscaled.size());
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const BimatrixEquilibrium& e = runs[r].equilibrium;
        EXPECT_LE(LargestGain(a, b, e.row, e.column), kTolerance * s * range)
            << "label " << r << ": not an equilibrium of the scaled game";
        EXPECT_LE(testing::PairDistance(e.row, e.column, unscaled[r].equilibrium.row,
                                        unscaled[r].equilibrium.column),
                  kTolerance)
            << "label " << r << ": not where the unscaled game's run ends";
      }
    }
  }
}

TEST(FinitePayoffScaleTest, CommitmentScalesByExactlyTheFactor) {
  auto solver = testing_solvers::MakeSdpSolver("csdp");
  for (const NamedBimatrix& g : Games()) {
    SCOPED_TRACE(g.name);
    const StackelbergCommitment unscaled = StrongStackelberg(g.a, g.b, *solver);
    const double range = g.a.maxCoeff() - g.a.minCoeff();
    for (int k = -12; k <= 12; ++k) {
      SCOPED_TRACE("payoffs × 1e" + std::to_string(k));
      const double s = std::pow(10.0, k);
      const StackelbergCommitment c = StrongStackelberg(s * g.a, s * g.b, *solver);
      EXPECT_NEAR(c.leader_value / s, unscaled.leader_value, kTolerance * range);
      EXPECT_EQ(c.follower_reply, unscaled.follower_reply);
      EXPECT_LE((c.leader_strategy - unscaled.leader_strategy).cwiseAbs().maxCoeff(), kTolerance);
    }
  }
}

// The compact coverage LPs of a security game (three targets, two
// resources, payoffs in [−5, 6]) at every scale: the same coverage, the
// defender's value times the factor.
TEST(FinitePayoffScaleTest, SecurityCoverageScalesByExactlyTheFactor) {
  auto solver = testing_solvers::MakeSdpSolver("csdp");
  const SecurityGame game{{{2, -3, -1, 4}, {1, -5, -2, 6}, {3, -1, 0, 2}}, 2};
  const SecurityCommitment unscaled = SolveSecurityGameCompact(game, *solver);
  for (int k = -12; k <= 12; ++k) {
    SCOPED_TRACE("payoffs × 1e" + std::to_string(k));
    const double s = std::pow(10.0, k);
    SecurityGame scaled = game;
    for (SecurityTarget& t : scaled.targets)
      t = {s * t.defender_covered, s * t.defender_uncovered, s * t.attacker_covered,
           s * t.attacker_uncovered};
    const SecurityCommitment c = SolveSecurityGameCompact(scaled, *solver);
    EXPECT_NEAR(c.defender_value / s, unscaled.defender_value, kTolerance * 8);
    EXPECT_EQ(c.attacked_target, unscaled.attacked_target);
    EXPECT_LE((c.coverage - unscaled.coverage).cwiseAbs().maxCoeff(), kTolerance);
  }
}

}  // namespace
}  // namespace gig::finite
