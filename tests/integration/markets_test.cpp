// The markets family run from examples/markets/ through the real registry,
// the nash and stackelberg concepts and Ipopt, compared to the closed-form
// equilibria of docs/markets.md (derived independently of the code) for
// several parameter sets; and its bad inputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gig/error.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

constexpr double kTolerance = 1e-6;

struct Market {
  double a, b;
  std::vector<double> costs;
};

RunReport RunWith(const std::string& example, const Market& m) {
  Document doc = LoadDocumentFile(ExamplePath(example));
  ApplyOverride(doc, "model.a=" + std::to_string(m.a));
  ApplyOverride(doc, "model.b=" + std::to_string(m.b));
  for (std::size_t i = 0; i < m.costs.size(); ++i)
    ApplyOverride(doc, "model.firms[" + std::to_string(i) + "].cost=" + std::to_string(m.costs[i]));
  return RunDocument(BuiltRegistry(), doc, RunOptions{});
}

double Quantity(const RunReport& r, const std::string& firm) {
  return r.result["steps"].back()["quantities"][firm].get<double>();
}

void ExpectConverged(const RunReport& r) {
  EXPECT_EQ(r.result["status"], "converged");
  EXPECT_EQ(r.result["summary"]["solver_failures"], 0);
  for (const auto& step : r.result["steps"])
    for (const auto& move : step["moves"])
      if (move.contains("status")) EXPECT_EQ(move["status"], "optimal") << move.dump();
}

// Cournot: bqᵢ = P − cᵢ summed gives P = (a + Σc)/(N + 1).
TEST(Markets, CournotEquilibriumMatchesClosedForm) {
  const std::vector<Market> sets{{100, 2, {10, 20, 30}}, {60, 0.5, {5, 7, 9}}, {12, 3, {1, 1, 2}}};
  for (const Market& m : sets) {
    SCOPED_TRACE("a = " + std::to_string(m.a) + ", b = " + std::to_string(m.b));
    const RunReport r = RunWith("markets/cournot.yaml", m);
    ExpectConverged(r);
    double sum = 0;
    for (double c : m.costs) sum += c;
    const double price = (m.a + sum) / (m.costs.size() + 1);
    const char* names[] = {"F1", "F2", "F3"};
    for (std::size_t i = 0; i < m.costs.size(); ++i)
      EXPECT_NEAR(Quantity(r, names[i]), (price - m.costs[i]) / m.b, kTolerance) << names[i];
    EXPECT_NEAR(r.result["summary"]["price"].get<double>(), price, kTolerance);
  }
}

// The same example with N = 1 (monopoly) to 6 firms: its firms and players
// lists replaced whole.
TEST(Markets, CournotWithNFirmsMatchesClosedForm) {
  for (int n : {1, 2, 4, 6}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    Document doc = LoadDocumentFile(ExamplePath("markets/cournot.yaml"));
    std::string firms = "[", players = "[";
    std::vector<double> costs;
    for (int i = 1; i <= n; ++i) {
      costs.push_back(2.0 + 1.5 * i);
      const std::string name = "G" + std::to_string(i);
      firms += (i > 1 ? ", " : "") + std::string("{name: ") + name +
               ", cost: " + std::to_string(costs.back()) + "}";
      players += (i > 1 ? ", " : "") + std::string("{name: ") + name + ", plugin: market-firm}";
    }
    ApplyOverride(doc, "model.firms=" + firms + "]");
    ApplyOverride(doc, "game.players=" + players + "]");
    const RunReport r = RunDocument(BuiltRegistry(), doc, RunOptions{});
    ExpectConverged(r);
    const double a = 100, b = 2;  // the example's demand
    double sum = 0;
    for (double c : costs) sum += c;
    const double price = (a + sum) / (n + 1);
    for (int i = 1; i <= n; ++i)
      EXPECT_NEAR(Quantity(r, "G" + std::to_string(i)), (price - costs[i - 1]) / b, kTolerance);
  }
}

// Stackelberg duopoly: q_L = (a − 2c_L + c_F)/(2b), q_F = (a − c_F − b q_L)/(2b).
TEST(Markets, StackelbergDuopolyMatchesClosedForm) {
  const std::vector<Market> sets{{20, 1, {2, 4}}, {100, 2, {10, 10}}, {9, 0.25, {1, 2}}};
  for (const Market& m : sets) {
    SCOPED_TRACE("a = " + std::to_string(m.a) + ", b = " + std::to_string(m.b));
    const RunReport r = RunWith("markets/stackelberg.yaml", m);
    ExpectConverged(r);
    const double cl = m.costs[0], cf = m.costs[1];
    const double ql = (m.a - 2 * cl + cf) / (2 * m.b);
    const double qf = (m.a - cf - m.b * ql) / (2 * m.b);
    EXPECT_NEAR(Quantity(r, "L"), ql, kTolerance);
    EXPECT_NEAR(Quantity(r, "F"), qf, kTolerance);
    // The leader anticipated exactly what the follower then did.
    const Json& last_leader_move = r.result["steps"][1]["moves"][0];
    EXPECT_EQ(last_leader_move["details"]["follower"], "F");
  }
}

// Leaders with their own followers, Nash among leaders (docs/markets.md):
// P = (a + 2Σc_L + Σc_F)/(1 + 3N), b q_Lᵢ = 2(P − c_Lᵢ), b q_Fᵢ = P − c_Fᵢ.
TEST(Markets, LeadersWithFollowersMatchClosedForm) {
  // costs in the example's firm order: L1, F1, L2, F2.
  const std::vector<Market> sets{
      {50, 1, {2, 6, 4, 8}}, {80, 2, {5, 5, 5, 5}}, {30, 0.5, {1, 3, 2, 2.5}}};
  for (const Market& m : sets) {
    SCOPED_TRACE("a = " + std::to_string(m.a) + ", b = " + std::to_string(m.b));
    const RunReport r = RunWith("markets/leaders.yaml", m);
    ExpectConverged(r);
    const double price = (m.a + 2 * (m.costs[0] + m.costs[2]) + m.costs[1] + m.costs[3]) / 7.0;
    EXPECT_NEAR(Quantity(r, "L1"), 2 * (price - m.costs[0]) / m.b, kTolerance);
    EXPECT_NEAR(Quantity(r, "F1"), (price - m.costs[1]) / m.b, kTolerance);
    EXPECT_NEAR(Quantity(r, "L2"), 2 * (price - m.costs[2]) / m.b, kTolerance);
    EXPECT_NEAR(Quantity(r, "F2"), (price - m.costs[3]) / m.b, kTolerance);
    EXPECT_NEAR(r.result["summary"]["price"].get<double>(), price, kTolerance);
  }
}

// ----- bad input -------------------------------------------------------------

const char* kDuopoly = R"(model:
  game: market
  a: 20
  firms:
    - {name: L, cost: 2}
    - {name: F, cost: 4}
game:
  concept: nash
  players:
    - name: L
      plugin: market-firm
      anticipates: {concept: stackelberg, anticipation: reaction,
                    follower: {plugin: market-follower, firm: F}}
    - {name: F, plugin: market-firm}
solver: {plugin: ipopt}
)";

ConfigError ComposeError(Document doc) {
  try {
    RunDocument(BuiltRegistry(), doc, RunOptions{});
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", "");
}

TEST(MarketsBadInput, CostAtOrAboveInterceptIsRejectedWithPathAndLine) {
  std::string text = kDuopoly;
  text.replace(text.find("cost: 4"), 7, "cost: 20");
  const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
  EXPECT_EQ(e.path(), "model.firms[1].cost");
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(e.message().find("no positive output"), std::string::npos) << e.what();
}

TEST(MarketsBadInput, FollowerThatNoPlayerControlsIsRejected) {
  std::string text = kDuopoly;
  text.erase(text.find("    - {name: F, plugin: market-firm}\n"),
             std::string("    - {name: F, plugin: market-firm}\n").size());
  const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
  EXPECT_EQ(e.path(), "game.players[0].anticipates.follower.firm");
  EXPECT_EQ(e.line(), 13);
  EXPECT_NE(e.message().find("no player controls it"), std::string::npos) << e.what();
}

TEST(MarketsBadInput, UnknownFollowerFirmIsRejected) {
  std::string text = kDuopoly;
  text.replace(text.find("firm: F}"), 8, "firm: G}");
  const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
  EXPECT_EQ(e.path(), "game.players[0].anticipates.follower.firm");
  EXPECT_EQ(e.line(), 13);
  EXPECT_NE(e.message().find("no firm 'G'"), std::string::npos) << e.what();
}

TEST(MarketsBadInput, FirmCannotFollowItself) {
  std::string text = kDuopoly;
  text.replace(text.find("firm: F}"), 8, "firm: L}");
  const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
  EXPECT_EQ(e.path(), "game.players[0].anticipates.follower.firm");
  EXPECT_NE(e.message().find("own follower"), std::string::npos) << e.what();
}

TEST(MarketsBadInput, LeaderWithoutFollowerIsRejected) {
  std::string text = kDuopoly;
  const std::string follower = ",\n                    follower: {plugin: market-follower, firm: F}";
  text.erase(text.find(follower), follower.size());
  const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
  EXPECT_EQ(e.path(), "game.players[0].anticipates.follower");
  EXPECT_NE(e.message().find("missing"), std::string::npos) << e.what();
}

// Decided when the run is composed (a config error with the key path), not
// at the first step.
TEST(MarketsBadInput, EnumeratingAContinuousFollowerIsAConfigErrorNamingReaction) {
  for (const std::string mode : {"enumerate", "scenarios"}) {
    std::string text = kDuopoly;
    text.replace(text.find("anticipation: reaction"), 22, "anticipation: " + mode);
    const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
    EXPECT_EQ(e.path(), "game.players[0].anticipates.anticipation") << mode;
    EXPECT_EQ(e.line(), 12) << mode;
    EXPECT_THAT(e.message(), HasSubstr("use its reaction (anticipation: reaction)")) << e.what();
  }
}

TEST(MarketsBadInput, ConicSolverForAMarketIsAConfigErrorAtTheSolver) {
  for (const std::string solver : {"csdp", "sdpa", "auto"}) {
    std::string text = kDuopoly;
    text.replace(text.find("{plugin: ipopt}"), 15, "{plugin: " + solver + "}");
    const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
    EXPECT_EQ(e.path(), "solver.plugin") << solver;
    EXPECT_EQ(e.line(), 15) << solver;
    EXPECT_THAT(e.message(), HasSubstr("'" + solver + "' is a conic solver; player"))
        << e.what();
    EXPECT_THAT(e.message(), HasSubstr("player 'L'")) << e.what();
  }
}

// Without a solver section the game's class of programs picks the solver: a
// market's firms solve NLPs, so the nonlinear family's default, and the MAS
// game's operators SDPs, so the conic one's.
TEST(SolverFamilies, WithoutASolverTheGameGetsItsFamilysDefault) {
  std::string market = kDuopoly;
  const std::size_t at = market.find("solver: {plugin: ipopt}");
  ASSERT_NE(at, std::string::npos);
  market.erase(at, std::string("solver: {plugin: ipopt}").size());
  const RunReport r = RunDocument(BuiltRegistry(), LoadDocumentString(market, "<duopoly>"), RunOptions{});
  EXPECT_EQ(r.result["config"]["solver"]["plugin"], "ipopt");
  EXPECT_EQ(r.result["status"], "converged");

  Document mas = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  mas.root.remove("solver");
  ApplyOverride(mas, "game.schedule.max_steps=2");
  const RunReport m = RunDocument(BuiltRegistry(), mas, RunOptions{});
  EXPECT_EQ(m.result["config"]["solver"]["plugin"], "auto");
  EXPECT_EQ(m.result["language"]["value_symbol"], "λ₂");
  EXPECT_EQ(r.result["language"]["value_symbol"], "P");
}

TEST(MarketsBadInput, ShorthandSolverKeepsItsLine) {
  std::string text = kDuopoly;
  text.replace(text.find("{plugin: ipopt}"), 15, "csdp");
  const ConfigError e = ComposeError(LoadDocumentString(text, "<duopoly>"));
  EXPECT_EQ(e.path(), "solver.plugin");
  EXPECT_EQ(e.line(), 15);
}

// c_F large: F's interior Stackelberg quantity (a + 2c_L − 3c_F)/(4b) would be
// negative. With F's reaction max(0, (a − c_F − b q_L)/(2b)) the leader's
// profit is (a + c_F − 2c_L − b q_L) q_L/2 for q_L ≤ (a − c_F)/b = q̄ and
// (a − c_L − b q_L) q_L beyond; here the monopoly quantity (a − c_L)/(2b)
// exceeds q̄ and earns more than the best of the first branch, so L deters
// entry: q_L = (a − c_L)/(2b), q_F = 0.
TEST(Markets, LeaderDetersEntryWhenThatPaysMore) {
  const std::vector<Market> sets{{20, 1, {2, 12}}, {40, 2, {4, 26}}};
  for (const Market& m : sets) {
    SCOPED_TRACE("a = " + std::to_string(m.a) + ", b = " + std::to_string(m.b));
    const double cl = m.costs[0], cf = m.costs[1];
    const double monopoly = (m.a - cl) / (2 * m.b), threshold = (m.a - cf) / m.b;
    const double first_branch = std::min((m.a + cf - 2 * cl) / (2 * m.b), threshold);
    const double first_profit = (m.a + cf - 2 * cl - m.b * first_branch) * first_branch / 2;
    ASSERT_GT(monopoly, threshold);
    ASSERT_GT((m.a - cl - m.b * monopoly) * monopoly, first_profit);
    const RunReport r = RunWith("markets/stackelberg.yaml", m);
    ExpectConverged(r);
    EXPECT_NEAR(Quantity(r, "L"), monopoly, kTolerance);
    EXPECT_NEAR(Quantity(r, "F"), 0.0, kTolerance);
    EXPECT_EQ(r.result["steps"].back()["moves"].size(), 2u);
  }
}

}  // namespace
}  // namespace gig::testing
