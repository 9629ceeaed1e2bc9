// A leader committing over a game of two followers, through configs (the
// composition tree: a finite-leader whose follower is a pure-nash node of two
// finite-players; examples/games_in_games/finite_commitment.yaml), on random
// integer games with payoffs in [0, 3] (ties are common), against the loops
// of tests/unit/finite/followers_brute_force.h:
//   - pure commitments (response: enumerate), optimistic and pessimistic:
//     the action, the followers' profile and the value of brute force;
//   - mixed commitments (response: plugin, one LP per followers' profile):
//     for two leader actions the best breakpoint of x = (t, 1 − t), for
//     three the best vertex of every profile's region; the realised profile
//     is an equilibrium at the realised x;
//   - gig verify: the leader's ε is exact (enumerated, or its own exact
//     decision) and equals the brute-force best minus the value now; the
//     example's run certified at every level.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "followers_brute_force.h"
#include "gig/certificate.h"
#include "gig/engine.h"
#include "gig/error.h"
#include "gig/finite/finite_game.h"
#include "gig/finite/game_generators.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using finite::NormalFormGame;
using finite::testing::ThreeTables;
using ::testing::HasSubstr;

// Player p's table as YAML: a list over L's actions of F1 × F2 matrices.
std::string Table(const NormalFormGame& g, int p) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < g.num_actions(0); ++i) {
    s << (i ? ", " : "") << "[";
    for (int j = 0; j < g.num_actions(1); ++j) {
      s << (j ? ", " : "") << "[";
      for (int k = 0; k < g.num_actions(2); ++k) s << (k ? ", " : "") << g.payoff(p, {i, j, k});
      s << "]";
    }
    s << "]";
  }
  return s.str() + "]";
}

std::string Actions(const std::string& prefix, int n) {
  std::string s = "[";
  for (int a = 0; a < n; ++a) s += (a ? ", " : "") + prefix + std::to_string(a);
  return s + "]";
}

std::string Config(const NormalFormGame& g, const std::string& response, const std::string& select) {
  return "model:\n  game: finite\n  players:\n"
         "    - {name: L, actions: " + Actions("a", g.num_actions(0)) + "}\n"
         "    - {name: F1, actions: " + Actions("f", g.num_actions(1)) + "}\n"
         "    - {name: F2, actions: " + Actions("g", g.num_actions(2)) + "}\n"
         "  payoffs:\n    L: " + Table(g, 0) + "\n    F1: " + Table(g, 1) + "\n    F2: " + Table(g, 2) +
         "\ngame:\n  concept: nash\n  schedule: {max_steps: 3}\n  players:\n"
         "    - name: L\n      plugin: finite-leader\n      anticipates:\n"
         "        concept: stackelberg\n        response: " + response + "\n"
         "        follower:\n          concept: pure-nash\n          favour: L\n"
         "          select: " + select + "\n          players:\n"
         "            - {name: F1, plugin: finite-player}\n"
         "            - {name: F2, plugin: finite-player}\n"
         "solver: {plugin: csdp}\n";
}

Document Doc(const std::string& yaml) { return LoadDocumentString(yaml, "finite_commitment.yaml"); }

// Where the run ended: each player's mixed strategy, in action order.
Eigen::VectorXd Strategy(const RunReport& r, const std::string& player, const std::string& prefix, int n) {
  const Json& s = r.result["steps"].back()["profile"][player];
  Eigen::VectorXd x(n);
  for (int a = 0; a < n; ++a) x[a] = s[prefix + std::to_string(a)].get<double>();
  return x;
}

int PureAction(const Eigen::VectorXd& x) {
  Eigen::Index a = 0;
  return x.maxCoeff(&a) == 1.0 && x.sum() == 1.0 ? static_cast<int>(a) : -1;
}

NormalFormGame Game(int m, int n1, int n2, std::uint64_t seed) {
  return finite::RandomIntegerGame({m, n1, n2}, 0, 3, seed);
}

TEST(FiniteCommitment, PureCommitmentsEqualBruteForce) {
  int ties = 0, infeasible_actions = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const int m = 2 + static_cast<int>(seed % 3), n1 = 2 + static_cast<int>(seed % 2), n2 = 2;
    const NormalFormGame g = Game(m, n1, n2, seed);
    const ThreeTables truth(g);
    for (const std::string select : {"optimistic", "pessimistic"}) {
      const std::string what = "seed " + std::to_string(seed) + " " + select;
      const finite::testing::PureTruth want = finite::testing::BestPureCommitment(truth, select == "optimistic");
      for (const auto& p : want.per_action) {
        if (!p) ++infeasible_actions;
        else if (p->equilibria > 1) ++ties;
      }
      const RunReport r = RunDocument(BuiltRegistry(), Doc(Config(g, "enumerate", select)), RunOptions{});
      const Json& move = r.result["steps"][1]["moves"][0];
      if (want.action < 0) {  // no action leaves the followers a pure equilibrium: L stays
        EXPECT_NE(move["status"], "optimal") << what << "\n" << move.dump(2);
        continue;
      }
      ASSERT_EQ(r.result["status"], "converged") << what << "\n" << r.result["summary"].dump();
      EXPECT_EQ(PureAction(Strategy(r, "L", "a", m)), want.action) << what;
      EXPECT_EQ(PureAction(Strategy(r, "F1", "f", n1)), want.pick.j) << what;
      EXPECT_EQ(PureAction(Strategy(r, "F2", "g", n2)), want.pick.k) << what;
      EXPECT_DOUBLE_EQ(r.result["steps"].back()["payoffs"]["L"].get<double>(), want.pick.value) << what;
      EXPECT_DOUBLE_EQ(move["value"].get<double>(), want.pick.value) << what;
    }
  }
  EXPECT_GT(ties, 20) << "the games should have followers' equilibria to select among";
  EXPECT_GT(infeasible_actions, 3) << "some actions should leave no pure equilibrium";
}

// The mixed commitment's run against `want`: the leader's value, and the
// realised followers' profile an equilibrium at the realised x.
void ExpectMixedCommitment(const NormalFormGame& g, const ThreeTables& truth, double want,
                           const std::string& what) {
  const RunReport r = RunDocument(BuiltRegistry(), Doc(Config(g, "plugin", "optimistic")), RunOptions{});
  const Json& move = r.result["steps"][1]["moves"][0];
  if (!std::isfinite(want)) {
    EXPECT_NE(move["status"], "optimal") << what << "\n" << move.dump(2);
    return;
  }
  ASSERT_EQ(r.result["status"], "converged") << what << "\n" << r.result["summary"].dump();
  const Eigen::VectorXd x = Strategy(r, "L", "a", g.num_actions(0));
  const int j = PureAction(Strategy(r, "F1", "f", g.num_actions(1)));
  const int k = PureAction(Strategy(r, "F2", "g", g.num_actions(2)));
  ASSERT_GE(j, 0) << what;
  ASSERT_GE(k, 0) << what;
  EXPECT_TRUE(truth.IsEquilibrium(x, j, k)) << what << " x " << x.transpose();
  const double tol = 1e-7 * truth.range[0];
  EXPECT_NEAR(truth.U(0, x, j, k), want, tol) << what;
  EXPECT_NEAR(r.result["steps"].back()["payoffs"]["L"].get<double>(), want, tol) << what;
  EXPECT_NEAR(move["value"].get<double>(), want, tol) << what;
}

// Mixed commitments beat pure ones in about one game in nine with payoffs
// in [0, 3]: games are drawn until 20 of them do, and every game drawn is
// compared.
bool BeatsPure(const ThreeTables& truth, double mixed) {
  const finite::testing::PureTruth pure = finite::testing::BestPureCommitment(truth, true);
  return std::isfinite(mixed) && (pure.action < 0 || mixed > pure.pick.value + 1e-6);
}

TEST(FiniteCommitment, MixedCommitmentsOfTwoActionsEqualTheBestBreakpoint) {
  int beats_pure = 0, games = 0;
  for (std::uint64_t seed = 1001; seed <= 2000 && beats_pure < 20; ++seed, ++games) {
    const NormalFormGame g = Game(2, 2 + static_cast<int>(seed % 2), 2 + static_cast<int>(seed % 3 == 0), seed);
    const ThreeTables truth(g);
    const double want = finite::testing::BestMixedByBreakpoints(truth).first;
    ExpectMixedCommitment(g, truth, want, "seed " + std::to_string(seed));
    beats_pure += BeatsPure(truth, want) ? 1 : 0;
  }
  RecordProperty("games", games);
  EXPECT_EQ(beats_pure, 20) << "in " << games << " games";
}

TEST(FiniteCommitment, MixedCommitmentsOfThreeActionsEqualTheBestVertex) {
  int beats_pure = 0, games = 0;
  for (std::uint64_t seed = 3001; seed <= 4000 && beats_pure < 20; ++seed, ++games) {
    const NormalFormGame g = Game(3, 2, 2 + static_cast<int>(seed % 2), seed);
    const ThreeTables truth(g);
    const double want = finite::testing::BestMixedByVertices(truth);
    ExpectMixedCommitment(g, truth, want, "seed " + std::to_string(seed));
    beats_pure += BeatsPure(truth, want) ? 1 : 0;
  }
  RecordProperty("games", games);
  EXPECT_EQ(beats_pure, 20) << "in " << games << " games";
}

// The example: its values as in its comment, against brute force.
TEST(FiniteCommitment, TheExampleEqualsBruteForce) {
  const RunReport r = RunExample("games_in_games/finite_commitment.yaml");
  ASSERT_EQ(r.result["status"], "converged") << r.result["summary"].dump();
  Composition c = Compose(BuiltRegistry(), LoadDocumentFile(ExamplePath("games_in_games/finite_commitment.yaml")));
  const ThreeTables truth(dynamic_cast<const finite::FiniteGame&>(*c.game).game());
  const auto [best, t] = finite::testing::BestMixedByBreakpoints(truth);
  EXPECT_DOUBLE_EQ(best, 2.0);
  EXPECT_DOUBLE_EQ(t, 0.5);
  const Json& last = r.result["steps"].back();
  EXPECT_NEAR(last["payoffs"]["L"].get<double>(), best, 1e-9);
  EXPECT_NEAR(last["profile"]["L"]["a0"].get<double>(), t, 1e-9);
  EXPECT_EQ(last["profile"]["F1"]["f1"], 1.0);
  EXPECT_EQ(last["profile"]["F2"]["g0"], 1.0);

  Document pure = LoadDocumentFile(ExamplePath("games_in_games/finite_commitment.yaml"));
  ApplyOverride(pure, "game.players[0].anticipates.response=enumerate");
  const RunReport p = RunDocument(BuiltRegistry(), pure, RunOptions{});
  const finite::testing::PureTruth want = finite::testing::BestPureCommitment(truth, true);
  EXPECT_EQ(want.action, 0);
  EXPECT_DOUBLE_EQ(want.pick.value, 1.0);
  EXPECT_DOUBLE_EQ(p.result["steps"].back()["payoffs"]["L"].get<double>(), want.pick.value);
  EXPECT_EQ(p.result["steps"].back()["profile"]["L"]["a0"], 1.0);
}

// gig verify at the start (every player uniform): the leader's ε is exact,
// the brute-force best minus its value after the followers' selected
// equilibrium at the uniform x.
TEST(FiniteCommitment, VerifyGivesTheExactEpsilon) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const NormalFormGame g = Game(2, 2, 2, seed);
    const ThreeTables truth(g);
    const auto now = finite::testing::Select(truth, Eigen::VectorXd::Constant(2, 0.5), true);
    const double best = finite::testing::BestMixedByBreakpoints(truth).first;
    const finite::testing::PureTruth pure = finite::testing::BestPureCommitment(truth, true);
    if (!now || !std::isfinite(best) || pure.action < 0) continue;  // the play from the start fails
    for (const std::string response : {"plugin", "enumerate"}) {
      Composition c = Compose(BuiltRegistry(), Doc(Config(g, response, "optimistic")));
      const Json cert = Certify(c, *c.game->InitialState(), CertificateOptions{});
      const Json& leader = cert["players"][0];
      const std::string what = "seed " + std::to_string(seed) + " " + response + "\n" + leader.dump(2);
      EXPECT_TRUE(leader["certified"].get<bool>()) << what;
      EXPECT_EQ(leader["method"], response == "plugin" ? "the leader's own exact decision"
                                                       : "enumerated decisions")
          << what;
      EXPECT_DOUBLE_EQ(leader["value_now"].get<double>(), now->value) << what;
      const double want = (response == "plugin" ? best : pure.pick.value) - now->value;
      EXPECT_NEAR(leader["epsilon"].get<double>(), want, 1e-7 * truth.range[0]) << what;
      ++checked;
    }
  }
  EXPECT_GT(checked, 8);
}

// gig verify on the example's run.json: every level certified, ε = 0 for L
// (its own exact decision: the optimum, where the run ended) and for F1 and
// F2 (at the selected equilibrium neither gains alone, every pure
// deviation tried).
TEST(FiniteCommitment, GigVerifyCertifiesTheExample) {
  const std::string dir = TempDir("finite-commitment-verify");
  ASSERT_EQ(RunGig("run " + ExamplePath("games_in_games/finite_commitment.yaml") + " -o " + dir +
                   "/out --quiet").status,
            0);
  const CommandResult v = RunGig("verify " + dir + "/out/run.json");
  EXPECT_EQ(v.status, 0) << v.output;
  std::ifstream in(dir + "/out/certificate.json");
  const Json cert = Json::parse(in);
  EXPECT_TRUE(cert["certified"].get<bool>()) << cert.dump(2);
  ASSERT_EQ(cert["players"].size(), 3u);
  EXPECT_EQ(cert["players"][0]["method"], "the leader's own exact decision");
  for (const Json& p : cert["players"]) {
    EXPECT_TRUE(p["certified"].get<bool>()) << p.dump(2);
    EXPECT_NEAR(p["epsilon"].get<double>(), 0.0, 1e-9) << p.dump(2);
  }
  EXPECT_DOUBLE_EQ(cert["players"][0]["value_now"].get<double>(), 2.0);
  std::filesystem::remove_all(dir);
}

std::string RefusalOf(const std::string& yaml) {
  try {
    Compose(BuiltRegistry(), Doc(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "composed, though it should be refused:\n" << yaml;
  return "";
}

TEST(FiniteCommitment, MixedCommitmentsNeedTheOptimisticPureNashNode) {
  const NormalFormGame g = Game(2, 2, 2, 1);
  const std::string pessimistic = RefusalOf(Config(g, "plugin", "pessimistic"));
  EXPECT_THAT(pessimistic, HasSubstr("game.players[0].anticipates.follower"));
  EXPECT_THAT(pessimistic, HasSubstr("optimistic"));
  std::string nash = Config(g, "plugin", "optimistic");
  nash.replace(nash.find("concept: pure-nash\n          favour: L\n          select: optimistic"),
               std::string("concept: pure-nash\n          favour: L\n          select: optimistic").size(),
               "concept: nash");
  EXPECT_THAT(RefusalOf(nash), HasSubstr("pure-nash"));
  // A leader that computes no decision of its own.
  std::string player = Config(g, "plugin", "optimistic");
  player.replace(player.find("plugin: finite-leader"), std::string("plugin: finite-leader").size(),
                 "plugin: finite-player");
  EXPECT_THAT(RefusalOf(player), HasSubstr("game.players[0].anticipates.response"));
}

}  // namespace
}  // namespace gig::testing
