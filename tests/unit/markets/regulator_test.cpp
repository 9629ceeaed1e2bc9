// The regulator (market-regulator): its decisions (gig::ContinuousDecisions),
// its value, total welfare, against consumer surplus + profits + tax revenue
// summed by hand, the market's record of the tax, and its closed-form optimal
// tax over a leader and n Cournot followers (docs/markets.md) against the
// three levels played through the plugins' own capabilities.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "gig/markets/firm_player.h"
#include "gig/markets/regulator.h"
#include "ipopt_solver.h"
#include "market_test_games.h"

namespace gig::markets {
namespace GIG_TEST_LOCAL {

using testing::Game;

// A regulator made from its YAML section, as the registry would (which also
// hands a player its `name`).
std::unique_ptr<Regulator> MakeRegulator(const std::shared_ptr<const MarketGame>& game,
                                         const std::string& yaml, const std::string& name = "R") {
  YAML::Node node =
      Validate(YAML::Load(yaml), Regulator::ParamSchema(), "game.players[1]", SourceInfo{});
  node["name"] = name;
  const Params params(node, "game.players[1]", SourceInfo{});
  std::unique_ptr<PluginObject> made = Regulator::Create(CreateContext{params, game});
  return std::unique_ptr<Regulator>(static_cast<Regulator*>(made.release()));
}

TEST(Regulator, ValueIsConsumerSurplusPlusProfitsPlusTaxRevenue) {
  const auto game = Game(40, 0.8, {3, 7, 5});
  const auto regulator = MakeRegulator(game, "{tax: {min: -10, max: 10}}");
  for (double t : {0.0, 2.5, -6.0}) {
    const std::vector<double> q{4.0, 1.5, 9.0};
    const MarketState s(q, t);
    const double total = q[0] + q[1] + q[2], price = 40 - 0.8 * total;
    const double consumer_surplus = 0.8 * total * total / 2;  // ∫₀^Q (P(x) − P) dx
    double profits = 0;
    for (int i = 0; i < 3; ++i) profits += (price - game->model().firms[i].cost - t) * q[i];
    EXPECT_NEAR(regulator->ValueAt(s, nullptr), consumer_surplus + profits + t * total, 1e-9)
        << "t = " << t;
  }
}

TEST(Regulator, DecidesATaxInItsBox) {
  const auto game = Game(40, 0.8, {3, 7});
  const auto regulator = MakeRegulator(game, "{tax: {min: -4, max: 2.5}}");
  const MarketState s({1.0, 2.0}, 1.0);
  const ContinuousDecisions::Box box = regulator->Bounds(s);
  EXPECT_EQ(box.lower, std::vector<double>{-4.0});
  EXPECT_EQ(box.upper, std::vector<double>{2.5});
  EXPECT_EQ(regulator->Current(s), std::vector<double>{1.0});
  const auto move = regulator->MoveTo(s, {-3.0});
  EXPECT_DOUBLE_EQ(move->Size(), 4.0);
  MarketState after = s;
  move->ApplyTo(after);
  EXPECT_EQ(after.tax(), -3.0);
  EXPECT_EQ(after.quantities(), s.quantities());
  EXPECT_DOUBLE_EQ(s.DistanceTo(after), 4.0);
  EXPECT_EQ(move->ToJson(), Json({{"tax", -3.0}}));
  EXPECT_THROW(regulator->MoveTo(s, {2.6}), Error);
  EXPECT_THROW(regulator->MoveTo(s, {}), Error);
  EXPECT_EQ(regulator->Controls(), std::vector<std::string>{"tax"});
}

TEST(Regulator, RefusesABoxUpsideDown) {
  const auto game = Game(40, 0.8, {3});
  try {
    MakeRegulator(game, "{tax: {min: 1, max: -1}}");
    FAIL() << "an empty box was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "game.players[1].tax.max");
  }
  EXPECT_THROW(MakeRegulator(game, "{tax: {min: 1}}"), ConfigError);
  EXPECT_THROW(MakeRegulator(game, "{tax: {min: .nan, max: 1}}"), ConfigError);
  EXPECT_THROW(MakeRegulator(game, "{}"), ConfigError);
}

// Alone (no subgame) the quantities are fixed and the tax is a transfer:
// staying is optimal, at the welfare where the market stands.
TEST(Regulator, CalledDirectlyItStays) {
  const auto game = Game(40, 0.8, {3, 7});
  const auto regulator = MakeRegulator(game, "{tax: {min: -4, max: 2.5}}");
  const MarketState s({1.0, 2.0}, 1.5);
  IpoptSolver ipopt;
  const Response r = regulator->BestResponse(s, {}, ipopt);
  ASSERT_NE(r.move, nullptr);
  EXPECT_EQ(r.move->Size(), 0.0);
  EXPECT_EQ(r.solve.status, SolveStatus::kOptimal);
  EXPECT_DOUBLE_EQ(r.value, regulator->ValueAt(s, nullptr));
  EXPECT_THROW(regulator->BestResponse(s, {std::make_shared<FollowerReaction>(1, "F1")}, ipopt),
               Error);
}

// The market records the tax and the welfare only when a regulator exists:
// untaxed runs describe what they always did.
TEST(Regulator, TheMarketRecordsTheTaxOnlyWithARegulator) {
  const auto untaxed = Game(40, 0.8, {3, 7});
  const auto state = untaxed->InitialState();
  EXPECT_FALSE(untaxed->Describe(*state).contains("tax"));
  for (const auto& [name, value] : untaxed->Columns(*state)) EXPECT_NE(name, "tax");

  const auto taxed = Game(40, 0.8, {3, 7});
  MakeRegulator(taxed, "{tax: {min: 1, max: 3}}");
  const auto start = taxed->InitialState();
  EXPECT_EQ(dynamic_cast<const MarketState&>(*start).tax(), 1.0);  // the bound nearest 0
  const MarketState s({2.0, 4.0}, 2.0);
  const Json d = taxed->Describe(s);
  EXPECT_EQ(d["tax"], 2.0);
  EXPECT_DOUBLE_EQ(d["profits"]["F0"].get<double>(), (40 - 0.8 * 6 - 3 - 2) * 2.0);
  EXPECT_DOUBLE_EQ(d["welfare"].get<double>(), 40 * 6 - 0.8 * 36 / 2 - (3 * 2 + 7 * 4));
  const auto restored = taxed->RestoreState(d, "steps[3]");
  EXPECT_EQ(dynamic_cast<const MarketState&>(*restored).tax(), 2.0);
  Json outside = d;
  outside["tax"] = 5.0;
  EXPECT_THROW(taxed->RestoreState(outside, "steps[3]"), ConfigError);
}

TEST(Regulator, TheMarketHasOneTax) {
  const auto game = Game(40, 0.8, {3, 7});
  MakeRegulator(game, "{tax: {min: -1, max: 1}}");
  MakeRegulator(game, "{tax: {min: -1, max: 1}}");
  EXPECT_THROW(game->InitialState(), ConfigError);
}

// The three levels played through the plugins' capabilities: for a tax t
// (the regulator's MoveTo), the leader's best quantity (its MoveTo, the
// followers' Gauss–Seidel best responses, its ValueAt), then the welfare
// (the regulator's ValueAt). Each level's value is quadratic in its decision
// (while every firm produces), so a parabola through three decisions finds
// its maximum.
double ParabolaTop(const std::function<double(double)>& f, double x0, double h) {
  const double v0 = f(x0 - h), v1 = f(x0), v2 = f(x0 + h);
  return x0 + h * (v0 - v2) / (2 * (v0 - 2 * v1 + v2));
}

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

TEST(Regulator, OptimalTaxOverALeaderAndNFollowersMatchesTheClosedForm) {
  const double a = 20, b = 2, c = 3;
  for (int n = 1; n <= 5; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const auto game = Game(a, b, std::vector<double>(n + 1, c));
    const auto regulator = MakeRegulator(game, "{tax: {min: -10, max: 10}}");
    const FirmPlayer leader(game, 0);
    const MarketState start(std::vector<double>(n + 1, 0.0), 0.0);
    auto after_leader = [&](double t) {
      MarketState taxed = start;
      regulator->MoveTo(taxed, {t})->ApplyTo(taxed);
      auto led = [&](double ql) {
        MarketState s = taxed;
        leader.MoveTo(s, {ql})->ApplyTo(s);
        return PlayFollowers(game, s);
      };
      const double ql =
          ParabolaTop([&](double x) { return leader.ValueAt(led(x), nullptr); }, 1.0, 0.5);
      return led(ql);
    };
    const double t = ParabolaTop(
        [&](double x) { return regulator->ValueAt(after_leader(x), nullptr); }, 0.0, 1.0);
    EXPECT_NEAR(t, -(a - c) / (2 * n + 1), 1e-6);
    // At t*, Q = (a − c − t)(2n + 1)/(2b(n + 1)) is the efficient (a − c)/b.
    EXPECT_NEAR(after_leader(t).Total(), (a - c) / b, 1e-6);
  }
}

}  // namespace
}  // namespace gig::markets
