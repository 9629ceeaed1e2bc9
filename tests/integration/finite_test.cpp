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
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gig/error.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/learning_dynamics.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/security_game.h"
#include "gig/finite/textbook_games.h"
#include "commitment_brute_force.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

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
    EXPECT_EQ(r.result["config"]["solver"]["plugin"], "auto");  // the conic family's default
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

// Two leaders, each committing against its own follower, playing Nash
// (examples/finite/two_leaders.yaml, derived in its comments): both commit to
// (½, ½), each follower replies R in its leader's favour, each leader's value
// is 3 + ½·½ = 3.25.
TEST(FiniteExamples, TwoLeadersEachCommitAgainstTheirOwnFollower) {
  const RunReport r = RunWith("finite/two_leaders.yaml");
  ExpectNoFailures(r);
  EXPECT_EQ(r.result["status"], "converged");
  const Json& last = r.result["steps"].back();
  for (const auto& [leader, follower] : {std::pair{"L1", "F1"}, std::pair{"L2", "F2"}}) {
    SCOPED_TRACE(leader);
    EXPECT_NEAR(Probability(last, leader, "U"), 0.5, 1e-7);
    EXPECT_EQ(Probability(last, follower, "R"), 1.0);
    EXPECT_NEAR(last["payoffs"][leader].get<double>(), 3.25, 1e-7);
  }
  int commitments = 0;
  for (const auto& move : r.result["steps"][1]["moves"]) {
    if (move["player"] != "L1" && move["player"] != "L2") continue;
    ++commitments;
    EXPECT_NEAR(move["value"].get<double>(), 3.25, 1e-7) << move.dump();
    EXPECT_EQ(move["details"]["follower_reply"], "R") << move.dump();
    EXPECT_EQ(move["details"]["follower"], move["player"] == "L1" ? "F1" : "F2");
  }
  EXPECT_EQ(commitments, 2);
}

// A leader of a 3-player game commits in the pair game that the third
// player's mixed strategy (fixed by `start`: nobody plays it) leaves: its
// value equals the brute force on that pair game, its tables summed here
// from the generated game's.
TEST(FiniteExamples, ALeaderOfAThreePlayerGameCommitsAgainstTheOthersMix) {
  const std::vector<double> third{0.7, 0.3};
  for (int seed : {2, 13, 31}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RunReport r = RunDoc(LoadDocumentString(
        "model:\n  game: finite\n  generate: {kind: random, actions: [3, 2, 2], seed: " +
            std::to_string(seed) + "}\n  start: {p3: [0.7, 0.3]}\n"
            "game:\n  concept: nash\n  schedule: {max_steps: 2}\n  players:\n"
            "    - name: p1\n      plugin: finite-player\n"
            "      anticipates: {concept: stackelberg,\n"
            "                    follower: {plugin: finite-follower, player: p2, leader: p1}}\n",
        "<three players>"));
    ExpectNoFailures(r);
    const finite::NormalFormGame g = finite::RandomIntegerGame({3, 2, 2}, 1, 9, seed);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 2), b = Eigen::MatrixXd::Zero(3, 2);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k) {
          a(i, j) += third[k] * g.payoff(0, {i, j, k});
          b(i, j) += third[k] * g.payoff(1, {i, j, k});
        }
    EXPECT_NEAR(r.result["steps"][1]["moves"][0]["value"].get<double>(),
                finite::testing::BruteForceCommitmentValue(a, b), 1e-7);
  }
}

// examples/finite/security.yaml, derived in its comments: the defender
// covers (gate, dock, depot) with (2/3, 1/3, 0) for a value of −4/3, and the
// attacker, indifferent between gate and dock, breaks the tie for it. With
// two resources the value equals the brute force on the normal form (the
// library's, of the same targets).
TEST(FiniteExamples, SecurityGameFromYamlCommitsToTheHandSolution) {
  const RunReport r = RunWith("finite/security.yaml");
  ExpectNoFailures(r);
  const Json& commit = r.result["steps"][1]["moves"][0];
  EXPECT_NEAR(commit["value"].get<double>(), -4.0 / 3, 1e-7) << commit.dump();
  const Json& last = r.result["steps"].back();
  EXPECT_NEAR(Probability(last, "defender", "gate"), 2.0 / 3, 1e-7);
  EXPECT_NEAR(Probability(last, "defender", "dock"), 1.0 / 3, 1e-7);
  EXPECT_NEAR(Probability(last, "defender", "depot"), 0.0, 1e-7);
  EXPECT_NEAR(last["payoffs"]["defender"].get<double>(), -4.0 / 3, 1e-7);
  EXPECT_NEAR(last["payoffs"]["attacker"].get<double>(), 1.0 / 3, 1e-7);

  const RunReport two = RunWith("finite/security.yaml", {"model.security.resources=2"});
  ExpectNoFailures(two);
  finite::SecurityGame game;
  game.resources = 2;
  game.targets = {{0, -4, -1, 3}, {0, -2, -1, 1}, {0, -1, -1, 0.2}};
  const finite::NormalFormGame normal = finite::SecurityNormalForm(game);
  EXPECT_NEAR(two.result["steps"][1]["moves"][0]["value"].get<double>(),
              finite::testing::BruteForceCommitmentValue(normal.RowPayoffs(), normal.ColumnPayoffs()),
              1e-7);
  EXPECT_TRUE(two.result["steps"][1]["profile"]["defender"].contains("gate_dock"));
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

// Lemke–Howson from each label of the battle of the sexes: by the index
// theory of its paths (Shapley 1974) every run ends at an equilibrium of
// index +1, so at one of the two pure ones, never at the mixed one (index
// −1); and both pure ones are reached.
TEST(FiniteExamples, LemkeHowsonOnTheBattleOfTheSexesReachesOnlyThePureEquilibria) {
  const RunReport r = RunWith("finite/equilibria.yaml", {"game.concept=lemke-howson"});
  EXPECT_EQ(r.result["status"], "converged");
  const Json& details = r.result["steps"][1]["moves"][0]["details"];
  ASSERT_EQ(details["runs"].size(), 4u);
  const Json& list = details["equilibria"];
  ASSERT_EQ(list.size(), 2u) << list.dump();
  std::set<double> row_opera;
  for (const auto& e : list) {
    const double p = e["profile"]["row"]["opera"].get<double>();
    const double q = e["profile"]["col"]["opera"].get<double>();
    const bool both_opera = std::abs(p - 1) < 1e-12 && std::abs(q - 1) < 1e-12;
    const bool both_football = std::abs(p) < 1e-12 && std::abs(q) < 1e-12;
    EXPECT_TRUE(both_opera || both_football) << e.dump();
    row_opera.insert(both_opera ? 1.0 : 0.0);
  }
  EXPECT_EQ(row_opera.size(), 2u);
  std::size_t labels = 0;
  for (const auto& e : list) labels += e["labels"].size();
  EXPECT_EQ(labels, 4u);
  EXPECT_EQ(details["runs"][0]["drops"], "row.opera");
}

// On generated games every run ends at one of the extreme equilibria the
// enumeration finds (itself checked against lrsnash), each distinct one
// listed once; `labels:` chooses the runs, in order.
TEST(FiniteExamples, LemkeHowsonRunsEndInTheEnumeratedSet) {
  for (int seed : {4, 9, 23}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RunReport r = RunDoc(LoadDocumentString(
        "model: {game: finite, generate: {kind: random, actions: [4, 5], seed: " +
            std::to_string(seed) + ", low: 0, high: 3}}\n"
            "game: {concept: lemke-howson, players: [{name: row, plugin: finite-player}, "
            "{name: col, plugin: finite-player}]}\n",
        "<lemke-howson>"));
    ExpectNoFailures(r);
    const finite::NormalFormGame g = finite::RandomIntegerGame({4, 5}, 0, 3, seed);
    const std::vector<finite::BimatrixEquilibrium> all =
        finite::EnumerateExtremeEquilibria(g.RowPayoffs(), g.ColumnPayoffs());
    const Json& details = r.result["steps"][1]["moves"][0]["details"];
    EXPECT_EQ(details["runs"].size(), 9u);
    const Json& list = details["equilibria"];
    for (std::size_t i = 0; i < list.size(); ++i) {
      int matches = 0;
      for (const finite::BimatrixEquilibrium& e : all) {
        double d = 0;
        for (int a = 0; a < 4; ++a)
          d = std::max(d, std::abs(list[i]["profile"]["row"]["a" + std::to_string(a + 1)]
                                       .get<double>() - e.row[a]));
        for (int a = 0; a < 5; ++a)
          d = std::max(d, std::abs(list[i]["profile"]["col"]["a" + std::to_string(a + 1)]
                                       .get<double>() - e.column[a]));
        matches += d <= 1e-9;
      }
      EXPECT_EQ(matches, 1) << list[i].dump();
      for (std::size_t j = 0; j < i; ++j) EXPECT_NE(list[i]["profile"], list[j]["profile"]);
    }
    EXPECT_LE(r.result["steps"][1]["nash_conv"].get<double>(), 1e-9);
  }
  const RunReport some = RunWith("finite/equilibria.yaml",
                                 {"game.concept=lemke-howson", "game.labels=[3, 1]"});
  const Json& runs = some.result["steps"][1]["moves"][0]["details"]["runs"];
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0]["label"], 3);
  EXPECT_EQ(runs[0]["drops"], "col.football");
  EXPECT_EQ(runs[1]["drops"], "row.football");
}

// examples/finite/lemke_howson.yaml: a 20×20 game, too large to enumerate;
// every equilibrium reached has NashConv 0 (to 1e-9) by this library's
// NashConv on the generated payoffs, and the players end at the first.
TEST(FiniteExamples, LemkeHowsonSolvesAGameTooLargeToEnumerate) {
  const RunReport r = RunWith("finite/lemke_howson.yaml");
  EXPECT_EQ(r.result["status"], "converged");
  const finite::NormalFormGame g = finite::RandomIntegerGame({20, 20}, 1, 9, 7);
  const Json& details = r.result["steps"][1]["moves"][0]["details"];
  EXPECT_EQ(details["runs"].size(), 40u);
  ASSERT_GE(details["equilibria"].size(), 1u);
  for (const auto& e : details["equilibria"]) {
    finite::MixedProfile profile(2, Eigen::VectorXd::Zero(20));
    for (int p = 0; p < 2; ++p)
      for (int a = 0; a < 20; ++a)
        profile[p][a] = e["profile"][p == 0 ? "row" : "col"]["a" + std::to_string(a + 1)].get<double>();
    EXPECT_LE(finite::NashConv(g, profile), 1e-9) << e.dump();
  }
  EXPECT_EQ(r.result["steps"][1]["profile"], details["equilibria"][0]["profile"]);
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

// `gig run` on `text` is exit 2 naming the file, c's line, key path and
// message, and writes nothing.
void ExpectRefused(const std::string& dir, const std::string& text, const BadCase& c) {
  const std::string path = WriteConfig(dir, text);
  const std::string out = dir + "/out";
  const CommandResult r = RunGig("run " + path + " -q -o " + out, "GIG_PLUGIN_PATH=");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(path + ":" + std::to_string(c.line) + ": " + c.path + ": "));
  EXPECT_THAT(r.output, HasSubstr(c.message));
  EXPECT_FALSE(std::filesystem::exists(out));
}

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
      {"payoff beyond 1e150", "[[2, 4], [1, 3]]", "[[2, 4], [-1e308, 3]]", "model.payoffs.row[1][0]",
       7, "expected a payoff within ±1e150 (larger ones could overflow the arithmetic: rescale the "
          "game), got -1e+308"},
      {"payoffs differing by less than 1e-150", "col: [[1, 0], [0, 1]]",
       "col: [[1e-200, 0], [0, 1e-200]]", "model.payoffs.col", 8,
       "the payoffs of 'col' differ by at most 1e-200, less than 1e-150"},
      {"unknown textbook", kTable, "  textbook: matching-penny\n", "model.textbook", 3, "did you mean 'matching-pennies'?"},
      {"unknown player's table", "col: [[1, 0]", "cl: [[1, 0]", "model.payoffs.cl", 8,
       "no player 'cl' (players: row, col)"},
      {"bad action name", "[U, D]", "[U, \"a b\"]", "model.players[0].actions[1]", 4,
       "expected a name"},
      {"three players, no leader named", "", "", "game.players[0].anticipates.follower", 9,
       "this game has 3 players (p1, p2, p3): name the player this follower follows (leader: "
       "<player>)"},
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
    ExpectRefused(dir, text, c);
  }
}

// A follower of a game of more than two players names its leader, which must
// be the player that anticipates it.
TEST(FiniteBadInput, AFollowerOfAManyPlayerGameFollowsTheLeaderThatAnticipatesIt) {
  const std::string head =
      "model:\n  game: finite\n  generate: {kind: random, actions: [2, 2, 2]}\n"
      "game:\n  concept: nash\n  players:\n    - name: p1\n      plugin: finite-player\n"
      "      anticipates:\n        concept: stackelberg\n"
      "        follower: {plugin: finite-follower, player: p2, leader: ";
  const std::vector<BadCase> cases{
      {"another player's follower", "p3", "", "game.players[0].anticipates.follower.leader", 11,
       "the follower of 'p3' is anticipated by the player controlling 'p1': a follower replies "
       "to its own leader"},
      {"no such player", "p9", "", "game.players[0].anticipates.follower.leader", 11,
       "no player 'p9' in the game (players: p1, p2, p3)"},
      {"itself", "p2", "", "game.players[0].anticipates.follower.leader", 11,
       "a player cannot follow itself"},
  };
  const std::string dir = TempDir("finite-bad-leader");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    ExpectRefused(dir, head + c.from + "}\n", c);
  }
}

// Refused at composition, at game.concept: a game of three players, and a
// 40×40 game, whose polytopes' searches could visit up to 5.6·10¹⁵ bases
// each (the upper bound theorem's count for a 40-polytope with 80 facets):
// more memory than any machine has. (13×13, refused while the enumeration
// tried every constraint subset, now runs.)
TEST(FiniteBadInput, AllEquilibriaNeedsAnEnumerableTwoPlayerGame) {
  for (const std::string actions : {"[2, 2, 2]", "[40, 40]"}) {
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
      EXPECT_THAT(e.message(), HasSubstr(actions == "[40, 40]"
                                             ? "for the vertices of the best-response polytopes"
                                             : "this game has 3 players"));
    }
  }
}

// lemke-howson: a label beyond the game's, a negative one and a game of three
// players are config errors at their keys.
TEST(FiniteBadInput, LemkeHowsonLabelsAndPlayers) {
  const std::string head = "model: {game: finite, generate: {kind: random, actions: ";
  const std::string tail =
      "}}\ngame:\n  concept: lemke-howson\n  players: [{name: p1, plugin: finite-player}]\n";
  const std::vector<BadCase> cases{
      {"label too large", "[2, 3]", "  labels: [1, 5]\n", "game.labels[1]", 5,
       "expected a label below 5 (0..1 row's actions, then col's), got 5"},
      {"negative label", "[2, 3]", "  labels: [-1]\n", "game.labels[0]", 5, "expected an integer ≥ 0"},
      {"three players", "[2, 2, 2]", "", "game.concept", 3,
       "lemke-howson follows paths of two-player games; this game has 3 players"},
  };
  const std::string dir = TempDir("finite-bad-lh");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    ExpectRefused(dir, head + c.from + tail + c.to, c);
  }
}

// security: bad targets and resources are config errors at their keys.
TEST(FiniteBadInput, SecurityGameKeys) {
  const std::string head = "model:\n  game: finite\n  security:\n";
  const std::string target = "{name: a, defender_covered: 1, defender_uncovered: -1, "
                             "attacker_covered: -1, attacker_uncovered: 1}";
  const std::string tail = "game: {concept: nash, players: [{name: defender, plugin: finite-player}]}\n";
  const std::vector<BadCase> cases{
      {"more resources than targets", "    resources: 2\n    targets: [" + target + "]\n", "",
       "model.security.resources", 4, "expected at most one resource per target (1 targets), got 2"},
      {"two targets of one name", "    targets: [" + target + ", " + target + "]\n", "",
       "model.security.targets[1].name", 4, "two targets are named 'a'"},
      {"missing payoff", "    targets: [{name: a, defender_covered: 1}]\n", "",
       "model.security.targets[0].defender_uncovered", 4, "missing required key 'defender_uncovered'"},
      {"no targets", "    targets: []\n", "", "model.security.targets", 4,
       "expected at least one target"},
      {"non-finite payoff", "    targets: [{name: a, defender_covered: .inf, defender_uncovered: 0, "
       "attacker_covered: 0, attacker_uncovered: 0}]\n", "", "model.security.targets[0].defender_covered", 4,
       "numbers must be finite"},
      {"payoff beyond 1e150", "    targets: [{name: a, defender_covered: 1, defender_uncovered: 0, "
       "attacker_covered: 0, attacker_uncovered: 2e150}]\n", "",
       "model.security.targets[0].attacker_uncovered", 4, "1e+150"},
      {"too many allocations", "    resources: 10\n    targets: [" + [&] {
         std::string list;
         for (int i = 0; i < 22; ++i)
           list += (i ? ", " : "") + std::string("{name: t") + std::to_string(i) +
                   ", defender_covered: 1, defender_uncovered: -1, attacker_covered: -1, "
                   "attacker_uncovered: 1}";
         return list;
       }() + "]\n", "", "model.security.resources", 4, "allocations, more than 20000"},
  };
  const std::string dir = TempDir("finite-bad-security");
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    ExpectRefused(dir, head + c.from + tail, c);
  }
}

TEST(FiniteCli, PluginsListsTheFinitePlugins) {
  const CommandResult r = RunGig("plugins", "GIG_PLUGIN_PATH=");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* name : {"finite", "finite-player", "finite-follower", "fictitious-play",
                           "all-equilibria", "lemke-howson"})
    EXPECT_THAT(r.output, HasSubstr(std::string(name) + " ")) << name;
}

// Every example runs with exit 0; the summary speaks the finite game's
// language (run.json's `language`): the assessed follower's value is the
// leader's payoff, its action a reply.
TEST(FiniteCli, ExamplesRunAndTheSummaryUsesTheFiniteLanguage) {
  const std::string dir = TempDir("finite-cli");
  for (const char* example : {"prisoners_dilemma", "matching_pennies",
                              "matching_pennies_fictitious_play", "commitment", "equilibria",
                              "two_leaders", "lemke_howson", "security"}) {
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
