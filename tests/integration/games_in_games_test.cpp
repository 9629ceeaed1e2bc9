// The composition tree: games nested in player slots to depth 4 (at most 16), a solver
// per node, control checked over the whole tree, and errors that name the
// key path of the node at fault. The market family gives the independent
// truth: nested Nash games of Cournot firms are one Cournot game, whose
// equilibrium has a closed form (docs/markets.md), P = (a + Σc)/(N + 1),
// qᵢ = (P − cᵢ)/b.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "gig/error.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

constexpr const char* kMarket = R"(
model:
  game: market
  a: 100
  b: 2
  firms:
    - {name: F1, cost: 10}
    - {name: F2, cost: 20}
    - {name: F3, cost: 30}
solver: {plugin: ipopt}
)";

Document Doc(const std::string& game) {
  return LoadDocumentString(std::string(kMarket) + game, "tree.yaml");
}

// The ConfigError composing `game` gives (a test failure when it composes).
std::string RefusalOf(const std::string& game) {
  try {
    Compose(BuiltRegistry(), Doc(game));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "composed, though it should be refused:\n" << game;
  return "";
}

double Quantity(const RunReport& r, const std::string& firm) {
  return r.result["steps"].back()["quantities"][firm].get<double>();
}

// Four game nodes: the top game, G1 within it, G2 within G1 and G3 within G2.
constexpr const char* kDepthFour = R"(
game:
  concept: nash
  schedule: {tolerance: 1e-10, max_steps: 300}
  players:
    - {name: F1, plugin: market-firm}
    - name: G1
      concept: nash
      schedule: {tolerance: 1e-11, max_steps: 300}
      players:
        - {name: F2, plugin: market-firm}
        - name: G2
          concept: nash
          schedule: {tolerance: 1e-11, max_steps: 300}
          players:
            - name: G3
              concept: nash
              schedule: {tolerance: 1e-11, max_steps: 300}
              players:
                - {name: F3, plugin: market-firm, solver: {plugin: ipopt, tol: 1e-10}}
)";

TEST(GamesInGames, DepthFourOfNestedNashGamesIsTheirCournotEquilibrium) {
  const RunReport r = RunDocument(BuiltRegistry(), Doc(kDepthFour), RunOptions{});
  ASSERT_EQ(r.result["status"], "converged") << r.result["summary"].dump();
  EXPECT_EQ(r.result["summary"]["solver_failures"], 0);
  const double price = (100.0 + 10 + 20 + 30) / 4;  // 40
  EXPECT_NEAR(Quantity(r, "F1"), (price - 10) / 2, 1e-6);
  EXPECT_NEAR(Quantity(r, "F2"), (price - 20) / 2, 1e-6);
  EXPECT_NEAR(Quantity(r, "F3"), (price - 30) / 2, 1e-6);
  // The nested play is recorded at its node, one level inside the other.
  const Json& g1 = r.result["steps"][1]["moves"][1];
  EXPECT_EQ(g1["player"], "G1");
  const Json& inner = g1["details"]["subgame"]["players"];
  ASSERT_EQ(inner.size(), 2u);
  EXPECT_EQ(inner[1]["name"], "G2");
  EXPECT_EQ(inner[1]["subgame"]["players"][0]["name"], "G3");
  EXPECT_EQ(inner[1]["subgame"]["players"][0]["subgame"]["players"][0]["name"], "F3");
  // The config as run keeps the tree and the solver given at its leaf.
  const Json& leaf = r.result["config"]["game"]["players"][1]["players"][1]["players"][0]["players"][0];
  EXPECT_EQ(leaf["solver"]["plugin"], "ipopt");
  EXPECT_EQ(leaf["solver"]["tol"], 1e-10);
}

// The command line (its progress lines read every move's value, and a game
// has none) and the certificate, which certifies every player within its
// own node.
TEST(GamesInGames, TheCommandLineRunsAndCertifiesEveryLevel) {
  const std::string dir = TempDir("tree-cli");
  {
    std::ofstream(dir + "/tree.yaml") << kMarket << kDepthFour << "verify: true\n";
  }
  const CommandResult r = RunGig("run " + dir + "/tree.yaml -o " + dir + "/out");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir + "/out/run.json");
  const Json run = Json::parse(in);
  const Json& c = run["certificate"];
  EXPECT_EQ(c["certified"], true) << c["verdict"];
  ASSERT_EQ(c["players"].size(), 3u);
  EXPECT_EQ(c["players"][0]["name"], "F1");
  EXPECT_FALSE(c["players"][0].contains("node"));
  EXPECT_EQ(c["players"][1]["node"], "game.players[1]");
  EXPECT_EQ(c["players"][2]["node"], "game.players[1].players[1].players[0]");
  for (const Json& p : c["players"]) EXPECT_LE(std::abs(p["epsilon"].get<double>()), 1e-6) << p.dump();
  EXPECT_TRUE(run["steps"][1]["moves"][1]["value"].is_null());  // G1 has no value of its own
  std::filesystem::remove_all(dir);
}

// A fault at the deepest node is a config error naming its key path.
TEST(GamesInGames, AnErrorAtDepthFourNamesItsKeyPath) {
  std::string game = kDepthFour;
  const std::string leaf = "{name: F3, plugin: market-firm, solver: {plugin: ipopt, tol: 1e-10}}";
  game.replace(game.find(leaf), leaf.size(), "{name: F3, plugin: market-firm, solver: {plugin: csdp}}");
  {
    const std::string refusal = RefusalOf(game);
    EXPECT_THAT(refusal, HasSubstr("game.players[1].players[1].players[0].players[0].solver.plugin"));
    EXPECT_THAT(refusal, HasSubstr("'csdp' is a conic solver"));
  }
  game = kDepthFour;
  game.replace(game.find(leaf), leaf.size(), "{name: F3, plugin: no-such-firm}");
  {
    const std::string refusal = RefusalOf(game);
    EXPECT_THAT(refusal, HasSubstr("game.players[1].players[1].players[0].players[0]"));
    EXPECT_THAT(refusal, HasSubstr("no-such-firm"));
  }
}

TEST(GamesInGames, APartControlledInTwoNodesIsRefused) {
  // F2 plays in the top game and again inside G1.
  const std::string game = R"(
game:
  concept: nash
  players:
    - {name: F2, plugin: market-firm}
    - name: G1
      concept: nash
      players:
        - {name: F1, plugin: market-firm}
        - {name: F2, plugin: market-firm}
)";
  {
    const std::string refusal = RefusalOf(game);
    EXPECT_THAT(refusal, HasSubstr("game.players[1].players[1]"));
    EXPECT_THAT(refusal, HasSubstr("controlled by two players"));
  }
}

TEST(GamesInGames, ASlotIsAPluginOrAGameNotBoth) {
  const std::string game = R"(
game:
  concept: nash
  players:
    - {name: G, plugin: market-firm, concept: nash, players: [{name: F1, plugin: market-firm}]}
)";
  {
    const std::string refusal = RefusalOf(game);
    EXPECT_THAT(refusal, HasSubstr("game.players[0]"));
    EXPECT_THAT(refusal, HasSubstr("not both"));
  }
}

TEST(GamesInGames, NestingIsBounded) {
  std::string game = "{name: F1, plugin: market-firm}";
  for (int i = 0; i < 20; ++i)
    game = "{name: G" + std::to_string(i) + ", concept: nash, players: [" + game + "]}";
  {
    const std::string refusal = RefusalOf("game: {concept: nash, players: [" + game + "]}\n");
    EXPECT_THAT(refusal, HasSubstr("nested more than 16 levels"));
  }
}

// A leader whose follower is a game needs decisions to try and a value to
// compare them by; a firm lists no finite decisions.
TEST(GamesInGames, ALeaderWithoutDecisionsToEnumerateIsRefused) {
  const std::string game = R"(
game:
  concept: nash
  players:
    - name: F1
      plugin: market-firm
      anticipates:
        concept: stackelberg
        response: enumerate
        follower:
          concept: nash
          players: [{name: F2, plugin: market-firm}, {name: F3, plugin: market-firm}]
)";
  {
    const std::string refusal = RefusalOf(game);
    EXPECT_THAT(refusal, HasSubstr("game.players[0].anticipates.response"));
    EXPECT_THAT(refusal, HasSubstr("lists no decisions to enumerate"));
  }
}

TEST(GamesInGames, ResponseIsRefusedForAFollowerPlugin) {
  const std::string game = R"(
game:
  concept: nash
  players:
    - name: F1
      plugin: market-firm
      anticipates:
        concept: stackelberg
        anticipation: reaction
        response: local
        follower: {plugin: market-follower, firm: F2}
    - {name: F2, plugin: market-firm}
)";
  {
    const std::string refusal = RefusalOf(game);
    EXPECT_THAT(refusal, HasSubstr("game.players[0].anticipates.response"));
  }
}

}  // namespace
}  // namespace gig::testing
