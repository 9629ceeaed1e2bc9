// The finite family run from examples/finite/ through the real registry,
// the nash, stackelberg, fictitious-play and all-equilibria concepts and
// CSDP, against numbers derived by hand (in the comments) or by gig_finite's
// own functions called here on the same payoffs; and its bad inputs, through
// the gig program (exit 2, the key path, nothing written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/learning_dynamics.h"
#include "gig/finite/textbook_games.h"
#include "commitment_brute_force.h"
#include "run_helpers.h"

namespace gig::testing {
namespace {

using ::testing::HasSubstr;

RunReport RunDoc(Document doc) { return RunDocument(BuiltRegistry(), doc, RunOptions{}); }

RunReport RunWith(const std::string& example, const std::vector<std::string>& overrides = {}) {
  Document doc = LoadDocumentFile(ExamplePath(example));
  for (const std::string& o : overrides) ApplyOverride(doc, o);
  return RunDoc(doc);
}

double Probability(const Json& step, const std::string& player, const std::string& action) {
  return step["profile"][player][action].get<double>();
}

void ExpectNoFailures(const RunReport& r) {
  EXPECT_EQ(r.result["summary"]["solver_failures"], 0);
  for (const auto& step : r.result["steps"])
    for (const auto& move : step["moves"])
      if (move.contains("status")) EXPECT_EQ(move["status"], "optimal") << move.dump();
}

// Defect strictly dominates for both (5 > 3, 1 > 0): both defect after one
// step, payoffs P = 1 each; the enumeration of the same payoffs finds that
// profile as the only equilibrium.
TEST(FiniteExamples, PrisonersDilemmaBestResponsesReachDefectDefect) {
  const RunReport r = RunWith("finite/prisoners_dilemma.yaml");
  EXPECT_EQ(r.result["status"], "converged");
  ExpectNoFailures(r);
  const Json& last = r.result["steps"].back();
  EXPECT_EQ(Probability(last, "row", "defect"), 1.0);
  EXPECT_EQ(Probability(last, "col", "defect"), 1.0);
  EXPECT_EQ(last["nash_conv"].get<double>(), 0.0);
  EXPECT_EQ(r.result["summary"]["nash_conv"].get<double>(), 0.0);
  EXPECT_EQ(last["payoffs"]["row"].get<double>(), 1.0);
  const finite::NormalFormGame pd = finite::PrisonersDilemma();
  const auto nash = finite::EnumerateExtremeEquilibria(pd.RowPayoffs(), pd.ColumnPayoffs());
  ASSERT_EQ(nash.size(), 1u);
  EXPECT_EQ(nash[0].row[1], 1.0);
  EXPECT_EQ(nash[0].column[1], 1.0);
}

// Matching pennies has no pure equilibrium: pure best responses alternate
// (row matches, col mismatches), a cycle of two states, never a fixed point.
// At every mismatched pure profile the loser could gain 2 (−1 → 1), the
// winner nothing: NashConv 2.
TEST(FiniteExamples, MatchingPenniesBestResponsesCycleToTheStepLimit) {
  const RunReport r = RunWith("finite/matching_pennies.yaml");
  EXPECT_EQ(r.result["status"], "step-limit");
  EXPECT_FALSE(r.result["summary"]["converged"].get<bool>());
  const Json& steps = r.result["steps"];
  ASSERT_EQ(steps.size(), 13u);  // step 0 and the 12 of max_steps
  for (std::size_t k = 1; k < steps.size(); ++k) {
    EXPECT_EQ(steps[k]["nash_conv"].get<double>(), 2.0) << k;
    EXPECT_NE(steps[k]["profile"], steps[k - 1]["profile"]) << k;
    if (k >= 3) EXPECT_EQ(steps[k]["profile"], steps[k - 2]["profile"]) << k;
  }
}

// Fictitious play in the plugin (each move scaled by 1/(k + 1)) against
// gig_finite's own FictitiousPlay on the same game and start: the same
// stopping round, frequencies and NashConv at every recorded round. (The
// tolerance is one no NashConv k/t of these rounds equals, so that rounding
// in the frequencies cannot decide the stop.)
TEST(FiniteExamples, FictitiousPlayMatchesTheLibrarysFictitiousPlay) {
  const RunReport example = RunWith("finite/matching_pennies_fictitious_play.yaml");
  EXPECT_EQ(example.result["status"], "converged");
  EXPECT_LE(example.result["summary"]["nash_conv"].get<double>(), 0.05);

  const RunReport r = RunWith("finite/matching_pennies_fictitious_play.yaml",
                              {"game.schedule.tolerance=0.0301", "game.schedule.max_steps=5000"});
  const finite::NormalFormGame mp = finite::MatchingPennies();
  const finite::FictitiousPlayResult lib =
      finite::FictitiousPlay(mp.RowPayoffs(), mp.ColumnPayoffs(), 0, 0, 5001, 0.0301);
  ASSERT_EQ(lib.outcome, finite::DynamicsOutcome::kConverged);
  EXPECT_EQ(r.result["status"], "converged");
  const Json& steps = r.result["steps"];
  // Round t of the library (t plays) is step t − 1 here (the start is play 1).
  EXPECT_EQ(static_cast<int>(steps.size()), lib.history.back().round);
  for (const finite::FictitiousPlayPoint& p : lib.history)
    EXPECT_NEAR(steps[p.round - 1]["nash_conv"].get<double>(), p.nash_conv, 1e-12) << p.round;
  EXPECT_NEAR(Probability(steps.back(), "row", "heads"), lib.row_frequencies[0], 1e-12);
  EXPECT_NEAR(Probability(steps.back(), "col", "heads"), lib.column_frequencies[0], 1e-12);
}

// On the prisoner's dilemma from (C, C) both defect ever after: after t plays
// the frequencies are (1/t, (t−1)/t) and each player's gain from defecting
// for sure is (1/t)·2 + ((t−1)/t)·1 − current... = (t + 1)/t², so NashConv
// = 2(t + 1)/t² (docs/finite.md). The run never reaches tolerance 0.
TEST(FiniteExamples, FictitiousPlayOnThePrisonersDilemmaFollowsTheClosedForm) {
  const RunReport r = RunWith("finite/matching_pennies_fictitious_play.yaml",
                              {"model.textbook=prisoners-dilemma", "game.schedule.tolerance=0",
                               "game.schedule.max_steps=40"});
  EXPECT_EQ(r.result["status"], "step-limit");
  const Json& steps = r.result["steps"];
  ASSERT_EQ(steps.size(), 41u);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const double t = static_cast<double>(k + 1);
    EXPECT_NEAR(steps[k]["nash_conv"].get<double>(), 2 * (t + 1) / (t * t), 1e-12) << k;
  }
}

// Conitzer & Sandholm: committing to (½, ½) the leader gets 3.5 (derived in
// commitment.yaml), against 2 in the only Nash equilibrium (from the
// enumeration of the same payoffs). The solver is csdp, the conic default.
TEST(FiniteExamples, CommitmentBeatsNash) {
  for (const std::string mode : {"scenarios", "enumerate"}) {
    SCOPED_TRACE(mode);
    const RunReport r =
        RunWith("finite/commitment.yaml", {"game.players[0].anticipates.anticipation=" + mode});
    EXPECT_EQ(r.result["status"], "converged");
    ExpectNoFailures(r);
    EXPECT_EQ(r.result["config"]["solver"]["plugin"], "csdp");
    const Json& leader = r.result["steps"][1]["moves"][0];
    EXPECT_NEAR(leader["value"].get<double>(), 3.5, 1e-9);
    EXPECT_EQ(leader["details"]["follower_reply"], "R");
    ASSERT_EQ(leader["details"]["lps"].size(), 2u);
    for (const auto& lp : leader["details"]["lps"]) EXPECT_EQ(lp["status"], "optimal");
    const Json& last = r.result["steps"].back();
    EXPECT_NEAR(Probability(last, "row", "U"), 0.5, 1e-9);
    EXPECT_EQ(Probability(last, "col", "R"), 1.0);
    EXPECT_NEAR(last["payoffs"]["row"].get<double>(), 3.5, 1e-9);
    EXPECT_NEAR(last["follower_value"].get<double>(), 3.5, 1e-9);
    Eigen::MatrixXd a(2, 2), b(2, 2);
    a << 2, 4, 1, 3;
    b << 1, 0, 0, 1;
    const auto nash = finite::EnumerateExtremeEquilibria(a, b);
    ASSERT_EQ(nash.size(), 1u);
    EXPECT_EQ(nash[0].row_payoff, 2.0);
  }
}


// Generated games, the row player leading and the column player leading
// (its payoffs transposed): the recorded commitment value equals the brute
// force on the same generator's payoffs.
TEST(FiniteExamples, CommitmentOnGeneratedGamesEqualsBruteForce) {
  for (int seed : {3, 11, 29}) {
    for (const std::string leader : {"row", "col"}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", leader " + leader);
      const std::string follower = leader == "row" ? "col" : "row";
      Document doc = LoadDocumentString(
          "model: {game: finite, generate: {kind: random, actions: [3, 4], seed: " +
              std::to_string(seed) + "}}\n"
              "game:\n  concept: nash\n  schedule: {max_steps: 3}\n  players:\n"
              "    - name: " + leader + "\n      plugin: finite-player\n"
              "      anticipates: {concept: stackelberg, anticipation: enumerate,\n"
              "                    follower: {plugin: finite-follower, player: " + follower + "}}\n",
          "<generated>");
      const RunReport r = RunDoc(doc);
      ExpectNoFailures(r);
      const finite::NormalFormGame g = finite::RandomIntegerGame({3, 4}, 1, 9, seed);
      const Eigen::MatrixXd a = g.RowPayoffs(), b = g.ColumnPayoffs();
      const double expected =
          leader == "row" ? finite::testing::BruteForceCommitmentValue(a, b)
                          : finite::testing::BruteForceCommitmentValue(b.transpose(), a.transpose());
      EXPECT_NEAR(r.result["steps"][1]["moves"][0]["value"].get<double>(), expected, 1e-7);
      EXPECT_NEAR(r.result["steps"][1]["follower_value"].get<double>(), expected, 1e-7);
    }
  }
}

// A solver that stops early: each LP's status is recorded, the response is
// a stay with that status, counted as a solver failure.
TEST(FiniteExamples, CommitmentReportsAnUnusableSolveStatus) {
  const RunReport r =
      RunWith("finite/commitment.yaml", {"solver={plugin: csdp, maxiter: 1}"});
  EXPECT_GT(r.result["summary"]["solver_failures"].get<int>(), 0);
  const Json& leader = r.result["steps"][1]["moves"][0];
  EXPECT_EQ(leader["status"], "iteration-limit") << leader.dump();
  EXPECT_THAT(leader["solver_message"].get<std::string>(), HasSubstr("the LP for follower reply"));
  EXPECT_EQ(leader["details"]["lps"][0]["status"], "iteration-limit");
  EXPECT_EQ(r.result["steps"][1]["profile"]["row"], r.result["steps"][0]["profile"]["row"]);
}

// Battle of the sexes: (opera, opera), (football, football) and the mixed
// equilibrium row (2/3, 1/3), col (1/3, 2/3) (each indifferent: row 2q = 1 −
// q, col p = 2(1 − p)), in any order.
TEST(FiniteExamples, AllEquilibriaOfTheBattleOfTheSexes) {
  const RunReport r = RunWith("finite/equilibria.yaml");
  EXPECT_EQ(r.result["status"], "converged");
  const Json& step = r.result["steps"][1];
  const Json& list = step["moves"][0]["details"]["equilibria"];
  ASSERT_EQ(list.size(), 3u);
  std::vector<std::pair<double, double>> expected{{1, 1}, {0, 0}, {2.0 / 3, 1.0 / 3}};
  for (const auto& [p, q] : expected) {
    int matches = 0;
    for (const auto& e : list)
      matches += std::abs(e["profile"]["row"]["opera"].get<double>() - p) < 1e-9 &&
                 std::abs(e["profile"]["col"]["opera"].get<double>() - q) < 1e-9;
    EXPECT_EQ(matches, 1) << p << ", " << q;
  }
  EXPECT_EQ(step["moves"][1]["details"]["equilibria_found"], 3);
  EXPECT_EQ(step["profile"], list[0]["profile"]);
  EXPECT_LE(step["nash_conv"].get<double>(), 1e-12);
}

// ----- the gig program ---------------------------------------------------------

std::string WriteConfig(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/game.yaml";
  std::ofstream(path) << text;
  return path;
}

const char* kGiven = R"(model:
  game: finite
  players:
    - {name: row, actions: [U, D]}
    - {name: col, actions: [L, R]}
  payoffs:
    row: [[2, 4], [1, 3]]
    col: [[1, 0], [0, 1]]
game:
  concept: nash
  players:
    - name: row
      plugin: finite-player
      anticipates: {concept: stackelberg, follower: {plugin: finite-follower, player: col}}
)";

// The players and payoffs of kGiven (lines 3 to 8).
const char* kTable =
    "  players:\n    - {name: row, actions: [U, D]}\n    - {name: col, actions: [L, R]}\n"
    "  payoffs:\n    row: [[2, 4], [1, 3]]\n    col: [[1, 0], [0, 1]]\n";

struct BadCase {
  std::string what, from, to, path;
  int line;
  std::string message;
};

TEST(FiniteBadInput, IsExitTwoWithTheKeyPathAndNothingWritten) {
  const std::vector<BadCase> cases{
      {"wrong payoff shape", "[1, 3]]", "[1, 3, 7]]", "model.payoffs.row[1]", 7,
       "expected 2 payoffs, one per action of col (L, R), got 3"},
      {"too few rows", "col: [[1, 0], [0, 1]]", "col: [[1, 0]]", "model.payoffs.col", 8,
       "expected a list of 2 rows"},
      {"NaN payoff", "[[1, 0], [0, 1]]", "[[1, .nan], [0, 1]]", "model.payoffs.col[0][1]", 8,
       "expected a number, got \".nan\""},
      {"infinite payoff", "[[2, 4], [1, 3]]", "[[2, 4], [-.inf, 3]]", "model.payoffs.row[1][0]", 7,
       "numbers must be finite"},
      {"overflowing payoff", "[[2, 4], [1, 3]]", "[[2, 1e999], [1, 3]]", "model.payoffs.row[0][1]",
       7, "numbers must be finite"},
      {"unknown textbook", kTable, "  textbook: matching-penny\n", "model.textbook", 3, "did you mean 'matching-pennies'?"},
      {"unknown player's table", "col: [[1, 0]", "cl: [[1, 0]", "model.payoffs.cl", 8,
       "no player 'cl' (players: row, col)"},
      {"bad action name", "[U, D]", "[U, \"a b\"]", "model.players[0].actions[1]", 4,
       "expected a name"},
      {"three players with a leader", "", "", "game.players[0].anticipates.follower", 9,
       "two-player game; this game has 3 players"},
      {"start not summing to 1", "game:\n  concept", "  start: {row: [0.5, 0.6]}\ngame:\n  concept",
       "model.start.row", 9, "expected probabilities that sum to 1, got a sum of 1.1"},
      {"start of the wrong size", "game:\n  concept", "  start: {col: [1]}\ngame:\n  concept",
       "model.start.col", 9, "expected 2 probabilities, one per action (L, R), got 1"},
      {"the game given twice", "game:\n  concept", "  textbook: matching-pennies\ngame:\n  concept",
       "model.textbook", 9, "the game is given twice (players and textbook)"},
      {"generate without kind", kTable, "  generate: {actions: [2, 2]}\n", "model.generate.kind", 3,
       "missing required key 'kind'"},
      {"coordination of unequal sizes", kTable,
       "  generate: {kind: coordination, actions: [2, 3]}\n", "model.generate.actions", 3,
       "the same number of actions"},
      {"a table given twice", "    col: [[1, 0], [0, 1]]\n", "    col: [[1, 0], [0, 1]]\n    row: [[0, 0], [0, 0]]\n",
       "model.payoffs.row", 9, "duplicate key 'row'"},
      {"own follower", "player: col}}", "player: row}}", "game.players[0].anticipates.follower.player",
       14, "cannot be its own follower"},
  };
  const std::string dir = TempDir("finite-bad");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    std::string text = kGiven;
    if (c.from.empty()) {  // three players: the game generated, its players p1, p2, p3
      text = "model:\n  game: finite\n  generate: {kind: random, actions: [2, 2, 2]}\n"
             "game:\n  concept: nash\n  players:\n    - name: p1\n      plugin: finite-player\n"
             "      anticipates: {concept: stackelberg, follower: {plugin: finite-follower, "
             "player: p2}}\n";
    } else {
      const std::size_t at = text.find(c.from);
      ASSERT_NE(at, std::string::npos);
      text.replace(at, c.from.size(), c.to);
    }
    const std::string path = WriteConfig(dir, text);
    const std::string out = dir + "/out";
    const CommandResult r = RunGig("run " + path + " -q -o " + out, "GIG_PLUGIN_PATH=");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(path + ":" + std::to_string(c.line) + ": " + c.path + ": "));
    EXPECT_THAT(r.output, HasSubstr(c.message));
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// Refused at composition, at game.concept: a game of three players, and a
// 13×13 game (C(26, 13) = 10400600 constraint subsets per polytope, more
// than the 3000000 the enumeration allows; 12×12 has 2704156).
TEST(FiniteBadInput, AllEquilibriaNeedsAnEnumerableTwoPlayerGame) {
  for (const std::string actions : {"[2, 2, 2]", "[13, 13]"}) {
    SCOPED_TRACE(actions);
    const Document doc = LoadDocumentString(
        "model: {game: finite, generate: {kind: random, actions: " + actions +
            "}}\ngame:\n  concept: all-equilibria\n  players: [{name: p1, plugin: finite-player}]\n",
        "<enumerate>");
    try {
      RunDoc(doc);
      ADD_FAILURE() << "no error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), "game.concept") << e.what();
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_THAT(e.message(), HasSubstr(actions == "[13, 13]" ? "10400600 constraint subsets"
                                                               : "this game has 3 players"));
    }
  }
}

TEST(FiniteCli, PluginsListsTheFinitePlugins) {
  const CommandResult r = RunGig("plugins", "GIG_PLUGIN_PATH=");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* name : {"finite", "finite-player", "finite-follower", "fictitious-play",
                           "all-equilibria"})
    EXPECT_THAT(r.output, HasSubstr(std::string(name) + " ")) << name;
}

// Every example runs with exit 0; the summary speaks the finite game's
// language (run.json's `language`): the assessed follower's value is the
// leader's payoff, its action a reply.
TEST(FiniteCli, ExamplesRunAndTheSummaryUsesTheFiniteLanguage) {
  const std::string dir = TempDir("finite-cli");
  for (const char* example : {"prisoners_dilemma", "matching_pennies",
                              "matching_pennies_fictitious_play", "commitment", "equilibria"}) {
    SCOPED_TRACE(example);
    const std::string out = dir + "/" + example;
    const CommandResult r = RunGig(
        "run " + ExamplePath("finite/" + std::string(example) + ".yaml") + " -q -o " + out,
        "GIG_PLUGIN_PATH=");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("final nash_conv: "));
    if (std::string(example) == "commitment") {
      EXPECT_THAT(r.output, HasSubstr("final leader's expected payoff after the "
                                      "follower's reply: 3.5"));
      EXPECT_THAT(r.output, HasSubstr("reply {\"player\":\"col\",\"action\":\"R\"}"));
      std::ifstream in(out + "/run.json");
      const Json run = Json::parse(in);
      EXPECT_EQ(run["language"]["value_symbol"], "NashConv");
      EXPECT_EQ(run["language"]["follower_action"], "reply");
      EXPECT_EQ(run["value_name"], "nash_conv");
    }
  }
}

}  // namespace
}  // namespace gig::testing
