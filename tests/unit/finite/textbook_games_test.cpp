// The textbook games: their equilibria as the books give them (enumeration
// and Lemke–Howson), NashConv 0 there and positive elsewhere, and the mixed
// profile arithmetic against sums written out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "equilibrium_test_support.h"
#include "gig/error.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/lemke_howson.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/textbook_games.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(v.size());
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

// The game's extreme equilibria are exactly `expected` (to 1e-12), and every
// Lemke–Howson run ends at one of them with NashConv 0.
void ExpectEquilibria(const NormalFormGame& game, const std::vector<BimatrixEquilibrium>& expected) {
  const Eigen::MatrixXd a = game.RowPayoffs(), b = game.ColumnPayoffs();
  const std::vector<BimatrixEquilibrium> found = EnumerateExtremeEquilibria(a, b);
  EXPECT_EQ(found.size(), expected.size());
  for (const auto& e : expected)
    EXPECT_LE(testing::Nearest(found, e.row, e.column).second, 1e-12)
        << "missing x = " << e.row.transpose() << ", y = " << e.column.transpose();
  for (const auto& e : found) {
    EXPECT_LE(testing::Nearest(expected, e.row, e.column).second, 1e-12)
        << "extra x = " << e.row.transpose() << ", y = " << e.column.transpose();
    EXPECT_NEAR(NashConv(game, {e.row, e.column}), 0.0, 1e-12);
  }
  for (const LemkeHowsonResult& r : LemkeHowsonAllLabels(a, b)) {
    EXPECT_LE(testing::Nearest(expected, r.equilibrium.row, r.equilibrium.column).second, 1e-12);
    EXPECT_GE(r.pivots, 1);
  }
}

TEST(FiniteTextbookTest, MatchingPenniesHasOnlyTheUniformEquilibrium) {
  ExpectEquilibria(MatchingPennies(), {{Vec({0.5, 0.5}), Vec({0.5, 0.5})}});
  // At (heads, heads) the column player gains 2 by switching: NashConv 2.
  EXPECT_DOUBLE_EQ(NashConv(MatchingPennies(), PureProfile(MatchingPennies(), {0, 0})), 2.0);
  EXPECT_DOUBLE_EQ(Exploitability(MatchingPennies(), PureProfile(MatchingPennies(), {0, 0})), 1.0);
}

TEST(FiniteTextbookTest, BattleOfTheSexesHasThreeEquilibria) {
  ExpectEquilibria(BattleOfTheSexes(), {{Vec({1, 0}), Vec({1, 0})},
                                        {Vec({0, 1}), Vec({0, 1})},
                                        {Vec({2.0 / 3, 1.0 / 3}), Vec({1.0 / 3, 2.0 / 3})}});
  // Uniform play: row gets (2+1)/4 = 3/4 but opera against (½, ½) gives 1;
  // column likewise: NashConv ½.
  EXPECT_NEAR(NashConv(BattleOfTheSexes(), UniformProfile(BattleOfTheSexes())), 0.5, 1e-15);
}

TEST(FiniteTextbookTest, PrisonersDilemmaHasOnlyDefectDefect) {
  ExpectEquilibria(PrisonersDilemma(), {{Vec({0, 1}), Vec({0, 1})}});
  // Mutual cooperation: each gains T − R = 2 by defecting.
  EXPECT_DOUBLE_EQ(NashConv(PrisonersDilemma(), PureProfile(PrisonersDilemma(), {0, 0})), 4.0);
}

TEST(FiniteTextbookTest, RockPaperScissorsHasOnlyTheUniformEquilibrium) {
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(3, 1.0 / 3);
  ExpectEquilibria(RockPaperScissors(), {{u, u}});
  EXPECT_DOUBLE_EQ(NashConv(RockPaperScissors(), PureProfile(RockPaperScissors(), {0, 0})), 2.0);
  // Row (½, ½, 0), column uniform: row gets 0 (so does any action), the
  // column's best reply paper gets ½: NashConv ½.
  EXPECT_NEAR(NashConv(RockPaperScissors(), {Vec({0.5, 0.5, 0}), u}), 0.5, 1e-15);
}

// Away from equilibrium NashConv is positive: random mixed profiles of the
// four games are never equilibria (their equilibria are isolated points).
TEST(FiniteTextbookTest, NashConvIsPositiveAwayFromEquilibrium) {
  for (const NormalFormGame& game :
       {MatchingPennies(), BattleOfTheSexes(), PrisonersDilemma(), RockPaperScissors()}) {
    MixedProfile p = UniformProfile(game);
    p[0][0] += 0.1;
    p[0][1] -= 0.1;
    EXPECT_GT(NashConv(game, p), 1e-3);
  }
}

// The expected payoffs and action values of a 3-player game against the
// sums written out over all pure profiles.
TEST(FiniteMixedProfileTest, PayoffsEqualExplicitTripleSums) {
  const NormalFormGame game = RandomIntegerGame({2, 3, 2}, -9, 9, 11);
  const MixedProfile s{Vec({0.3, 0.7}), Vec({0.2, 0.5, 0.3}), Vec({0.9, 0.1})};
  std::vector<double> value(3, 0.0);
  Eigen::VectorXd second_player_values = Eigen::VectorXd::Zero(3);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) {
        const double prob = s[0][i] * s[1][j] * s[2][k];
        for (int p = 0; p < 3; ++p) value[p] += prob * game.payoff(p, {i, j, k});
        second_player_values[j] += s[0][i] * s[2][k] * game.payoff(1, {i, j, k});
      }
  const std::vector<double> got = ExpectedPayoffs(game, s);
  for (int p = 0; p < 3; ++p) EXPECT_NEAR(got[p], value[p], 1e-12);
  EXPECT_LE((ActionValues(game, s, 1) - second_player_values).cwiseAbs().maxCoeff(), 1e-12);
  double nash_conv = 0;
  const std::vector<double> best = BestResponseValues(game, s);
  for (int p = 0; p < 3; ++p) nash_conv += best[p] - value[p];
  EXPECT_NEAR(NashConv(game, s), nash_conv, 1e-12);
  EXPECT_NEAR(best[1], second_player_values.maxCoeff(), 1e-12);
}

// The pair game of players 2 (leader) and 0 (follower) of a 3-player game,
// player 1 mixing, against the sums written out; in a bimatrix game, the
// tables themselves, bit for bit, whichever player leads.
TEST(FiniteMixedProfileTest, PairPayoffsAreTheOthersExpectation) {
  const NormalFormGame game = RandomIntegerGame({2, 3, 4}, -9, 9, 17);
  const MixedProfile s{Vec({0.3, 0.7}), Vec({0.2, 0.5, 0.3}), Vec({0.1, 0.2, 0.3, 0.4})};
  const PairPayoffs pair = ReduceToPair(game, s, 2, 0);
  ASSERT_EQ(pair.leader.rows(), 4);
  ASSERT_EQ(pair.leader.cols(), 2);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 2; ++i) {
      double leader = 0, follower = 0;
      for (int j = 0; j < 3; ++j) {
        leader += s[1][j] * game.payoff(2, {i, j, k});
        follower += s[1][j] * game.payoff(0, {i, j, k});
      }
      EXPECT_NEAR(pair.leader(k, i), leader, 1e-12);
      EXPECT_NEAR(pair.follower(k, i), follower, 1e-12);
    }
  const NormalFormGame two = RandomIntegerGame({3, 2}, -9, 9, 5);
  const MixedProfile u = UniformProfile(two);
  const PairPayoffs row_leads = ReduceToPair(two, u, 0, 1), col_leads = ReduceToPair(two, u, 1, 0);
  EXPECT_EQ(row_leads.leader, two.RowPayoffs());
  EXPECT_EQ(row_leads.follower, two.ColumnPayoffs());
  EXPECT_EQ(col_leads.leader, Eigen::MatrixXd(two.ColumnPayoffs().transpose()));
  EXPECT_EQ(col_leads.follower, Eigen::MatrixXd(two.RowPayoffs().transpose()));
  EXPECT_THROW(ReduceToPair(two, u, 1, 1), Error);
  EXPECT_THROW(ReduceToPair(two, u, 0, 2), Error);
}

// A 3-player coordination game: every "all play a" profile is a pure
// equilibrium (a lone deviator gets 0 instead of w_a ≥ 1), so NashConv is 0
// there; at "all uniform" each player gets Σ_a w_a/k³ but could get
// max_a w_a/k², so NashConv = 3 (max w/k² − Σw/k³) > 0.
TEST(FiniteMixedProfileTest, CoordinationGameNashConvAtPureAndUniformProfiles) {
  const int k = 3;
  const NormalFormGame game = RandomCoordinationGame(3, k, 1, 9, 21);
  double max_w = 0, sum_w = 0;
  for (int a = 0; a < k; ++a) {
    EXPECT_EQ(NashConv(game, PureProfile(game, {a, a, a})), 0.0);
    const double w = game.payoff(0, {a, a, a});
    max_w = std::max(max_w, w);
    sum_w += w;
  }
  EXPECT_NEAR(NashConv(game, UniformProfile(game)), 3 * (max_w / (k * k) - sum_w / (k * k * k)),
              1e-12);
  // (0, 0, 1): only player 2 can make everyone agree, gaining w₀; at
  // (0, 1, 2) nobody can alone, so it is an equilibrium too.
  EXPECT_EQ(NashConv(game, PureProfile(game, {0, 0, 1})), game.payoff(0, {0, 0, 0}));
  EXPECT_EQ(NashConv(game, PureProfile(game, {0, 1, 2})), 0.0);
}

TEST(FiniteMixedProfileTest, RejectsProfilesThatAreNotDistributions) {
  const NormalFormGame game = MatchingPennies();
  EXPECT_THROW(ExpectedPayoffs(game, {Vec({0.5, 0.5})}), Error);
  EXPECT_THROW(ExpectedPayoffs(game, {Vec({0.5, 0.6}), Vec({0.5, 0.5})}), Error);
  EXPECT_THROW(ExpectedPayoffs(game, {Vec({1.5, -0.5}), Vec({0.5, 0.5})}), Error);
  EXPECT_THROW(ExpectedPayoffs(game, {Vec({1, 0, 0}), Vec({0.5, 0.5})}), Error);
  EXPECT_THROW(ExpectedPayoffs(game, {Vec({std::nan(""), 1}), Vec({0.5, 0.5})}), Error);
}

}  // namespace
}  // namespace gig::finite
