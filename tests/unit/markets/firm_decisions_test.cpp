// The firm as the leader of a subgame (gig::ContinuousDecisions) and its
// value (gig::CertifiableValue) under a tax, against hand-computed profits and
// the closed form of a leader over n Cournot followers (docs/markets.md).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gig/markets/firm_player.h"
#include "gig/markets/firm_program.h"
#include "ipopt_solver.h"
#include "market_test_games.h"

namespace gig::markets {
namespace GIG_TEST_LOCAL {

using testing::Game;

// (a − bQ − cᵢ − t) qᵢ, written out.
double Profit(double a, double b, double c, double t, const std::vector<double>& q, int i) {
  double total = 0.0;
  for (double x : q) total += x;
  return (a - b * total - c - t) * q[i];
}

TEST(FirmDecisions, BoxEndsWhereTheMarginIsNegativeWhateverTheOthersDo) {
  const auto game = Game(30, 1.5, {3, 5});
  const FirmPlayer firm(game, 0);
  for (double t : {0.0, 2.0, -4.0, 40.0}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const MarketState s({0.0, 2.0}, t);
    const ContinuousDecisions::Box box = firm.Bounds(s);
    ASSERT_EQ(box.lower.size(), 1u);
    ASSERT_EQ(box.upper.size(), 1u);
    EXPECT_EQ(box.lower[0], 0.0);
    const double upper = std::max(0.0, (30 - 3 - t) / 1.5);
    EXPECT_NEAR(box.upper[0], upper, 1e-12);
    // Alone in the market at the upper end it earns nothing; beyond, a loss.
    if (upper > 0) {
      EXPECT_NEAR(Profit(30, 1.5, 3, t, {upper, 0.0}, 0), 0.0, 1e-9);
      EXPECT_LT(Profit(30, 1.5, 3, t, {upper + 0.1, 0.0}, 0), 0.0);
    }
  }
  // The box holds where the firm stands, even beyond the bound.
  EXPECT_EQ(firm.Bounds(MarketState({50.0, 0.0})).upper[0], 50.0);
}

TEST(FirmDecisions, CurrentIsItsQuantityAndMoveToSetsIt) {
  const auto game = Game(30, 1.5, {3, 5});
  const FirmPlayer firm(game, 1);
  MarketState s({1.0, 2.0}, 0.5);
  EXPECT_EQ(firm.Current(s), std::vector<double>{2.0});
  const auto move = firm.MoveTo(s, {7.25});
  EXPECT_DOUBLE_EQ(move->Size(), 5.25);
  MarketState after = s;
  move->ApplyTo(after);
  EXPECT_EQ(after.quantities(), (std::vector<double>{1.0, 7.25}));
  EXPECT_EQ(after.tax(), 0.5);
  EXPECT_DOUBLE_EQ(s.DistanceTo(after), move->Size());
  EXPECT_THROW(firm.MoveTo(s, {}), Error);
  EXPECT_THROW(firm.MoveTo(s, {1.0, 2.0}), Error);
  EXPECT_THROW(firm.MoveTo(s, {-1.0}), Error);
  EXPECT_THROW(firm.MoveTo(s, {std::nan("")}), Error);
}

TEST(FirmDecisions, ValueAtIsItsProfitUnderTheTax) {
  const auto game = Game(30, 1.5, {3, 5, 4});
  for (double t : {0.0, 1.25, -2.0}) {
    const std::vector<double> q{2.0, 3.5, 1.0};
    const MarketState s(q, t);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(FirmPlayer(game, i).ValueAt(s, nullptr),
                  Profit(30, 1.5, game->model().firms[i].cost, t, q, i), 1e-12)
          << "firm " << i << ", t = " << t;
  }
}

// The tax enters every firm's program and closed-form response as a cost.
TEST(FirmDecisions, BestResponsesPayTheTax) {
  const auto game = Game(30, 1.5, {3, 5, 4});
  const MarketState s({1.0, 2.0, 3.0}, 2.5);
  IpoptSolver ipopt;
  const NonlinearResult r = ipopt.Solve(FirmProgram(game->model(), s, 0));
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  const double q = (30 - 3 - 2.5 - 1.5 * 5) / 3.0;  // (a − c − t − bR)/(2b)
  EXPECT_NEAR(r.y[0], q, 1e-8);
  const auto closed = FirmPlayer(game, 0).ClosedFormResponse(s, {});
  ASSERT_TRUE(closed.has_value());
  EXPECT_NEAR(closed->details["quantity"].get<double>(), q, 1e-12);
  const MarketState leader_state({0.0, 0.0, 3.0}, 2.5);
  const NonlinearResult l = ipopt.Solve(FirmProgram(game->model(), leader_state, 0, 1));
  ASSERT_EQ(l.status, SolveStatus::kOptimal) << l.solver_message;
  // (a + c_F − 2c_L − bR₋)/(2b) with c → c + t: the tax enters as −t.
  EXPECT_NEAR(l.y[0], (30 + 5 - 2 * 3 - 2.5 - 1.5 * 3) / 3.0, 1e-8);
}

// The followers' Cournot equilibrium after the leader's move, played by
// Gauss–Seidel best responses (each follower's closed-form response).
MarketState PlayFollowers(const std::shared_ptr<const MarketGame>& game, MarketState s) {
  const int firms = static_cast<int>(s.quantities().size());
  for (int sweep = 0; sweep < 10000; ++sweep) {
    const MarketState before = s;
    for (int f = 1; f < firms; ++f)
      FirmPlayer(game, f).ClosedFormResponse(s, {})->move->ApplyTo(s);
    if (s.DistanceTo(before) < 1e-15) break;
  }
  return s;
}

// The leader's value through its own capabilities (MoveTo, the followers'
// play, ValueAt), maximised by a parabola through three decisions (the
// profit is quadratic in q_L while the followers produce), equals the closed
// form q_L = (a − c − t)/(2b), q_F = (a − c − t)/(2b(n + 1)).
TEST(FirmDecisions, LeaderOverNCournotFollowersMatchesTheClosedForm) {
  const double a = 20, b = 2, c = 3;
  for (double t : {0.0, 1.5}) {
    for (int n = 1; n <= 5; ++n) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", t = " + std::to_string(t));
      const auto game = Game(a, b, std::vector<double>(n + 1, c));
      const FirmPlayer leader(game, 0);
      const MarketState start(std::vector<double>(n + 1, 0.0), t);
      auto value = [&](double ql) {
        MarketState s = start;
        leader.MoveTo(s, {ql})->ApplyTo(s);
        return leader.ValueAt(PlayFollowers(game, s), nullptr);
      };
      const double h = 0.5, x0 = 1.0;
      const double v0 = value(x0 - h), v1 = value(x0), v2 = value(x0 + h);
      const double best = x0 + h * (v0 - v2) / (2 * (v0 - 2 * v1 + v2));
      EXPECT_NEAR(best, (a - c - t) / (2 * b), 1e-6);
      MarketState s = start;
      leader.MoveTo(s, {best})->ApplyTo(s);
      s = PlayFollowers(game, s);
      for (int f = 1; f <= n; ++f)
        EXPECT_NEAR(s.quantity(f), (a - c - t) / (2 * b * (n + 1)), 1e-6) << "follower " << f;
      EXPECT_LE(best, leader.Bounds(start).upper[0]);
    }
  }
}

}  // namespace
}  // namespace gig::markets
