// The N-layer examples (examples/n_layer/): three layers with three players,
// four layers with a split layer and a layer nobody controls. Every check is
// made from run.json against independent truth: the links, weights and λ₂
// under every single cut are recomputed here from the recorded positions, the
// ownership of robots from the config's `controls`, distances from positions.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "gig/engine.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

const std::vector<std::string> kExamples = {"n_layer/three_layers.yaml",
                                            "n_layer/four_layers_split.yaml"};

Eigen::Vector3d Position(const Json& step, std::size_t i) {
  const Json& p = step["positions"][i];
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

std::map<std::string, std::size_t> RobotIndex(const Json& result) {
  std::map<std::string, std::size_t> index;
  const Json& robots = result["model"]["robots"];
  for (std::size_t i = 0; i < robots.size(); ++i) index[robots[i].get<std::string>()] = i;
  return index;
}

// The robots each player controls, from its `controls` (layer names or ids).
std::map<std::string, std::set<std::string>> Owners(const Json& result) {
  std::map<std::string, std::set<std::string>> layer_robots;
  for (const auto& layer : result["model"]["layers"])
    for (const auto& r : layer["robots"]) layer_robots[layer["name"]].insert(r.get<std::string>());
  std::map<std::string, std::set<std::string>> owners;
  for (const auto& p : result["config"]["game"]["players"])
    for (const auto& c : p["controls"]) {
      const std::string name = c.get<std::string>();
      auto& mine = owners[p["name"].get<std::string>()];
      if (layer_robots.count(name))
        mine.insert(layer_robots[name].begin(), layer_robots[name].end());
      else
        mine.insert(name);
    }
  return owners;
}

// λ₂ of the recorded network at `step` with link `cut` removed (−1: none):
// weights f(d) = δ^((c₁ − d)/(c₁ − c₂)) of squared distance, own Laplacian.
double Lambda2(const Json& result, const Json& step, int cut) {
  const Json& w = result["config"]["model"]["weight"];
  const double delta = w["delta"], c1 = w["c1"], c2 = w["c2"];
  const auto index = RobotIndex(result);
  const int n = static_cast<int>(index.size());
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(n, n);
  const Json& links = result["model"]["links"];
  for (int l = 0; l < static_cast<int>(links.size()); ++l) {
    if (l == cut) continue;
    const std::size_t a = index.at(links[l]["robots"][0]), b = index.at(links[l]["robots"][1]);
    const double d = (Position(step, a) - Position(step, b)).squaredNorm();
    const double weight = std::pow(delta, (c1 - d) / (c1 - c2));
    lap(a, b) -= weight;
    lap(b, a) -= weight;
    lap(a, a) += weight;
    lap(b, b) += weight;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(lap, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

// The worst single cut, by trying every unprotected link (the examples'
// attackers have budget 1 and target all links; every weight is > 0).
double RobustLambda2(const Json& result, const Json& step) {
  double worst = std::numeric_limits<double>::infinity();
  const Json& links = result["model"]["links"];
  for (int l = 0; l < static_cast<int>(links.size()); ++l)
    if (!links[l]["protected"].get<bool>()) worst = std::min(worst, Lambda2(result, step, l));
  return worst;
}

// Steps without their timings.
Json WithoutTimings(Json steps) {
  for (auto& s : steps)
    for (auto& m : s["moves"]) m.erase("seconds");
  return steps;
}

void CheckSizeAndSetUp(const Json& r) {
  EXPECT_GE(r["model"]["robots"].size(), 20u);
  EXPECT_GE(r["model"]["layers"].size(), 3u);
  EXPECT_EQ(r["summary"]["solver_failures"].get<int>(), 0);
  for (const auto& p : r["config"]["game"]["players"]) {
    EXPECT_EQ(p["formulation"], "linearized") << p["name"];
    // What RobustLambda2 assumes of the attack and the weights.
    EXPECT_EQ(p["anticipates"]["follower"]["budget"], 1) << p["name"];
    EXPECT_EQ(p["anticipates"]["follower"]["targets"], "all") << p["name"];
  }
  const Json& w = r["config"]["model"]["weight"];
  EXPECT_FALSE(w["cap_below_c1"].get<bool>());
  EXPECT_FALSE(w["cutoff_beyond_c2"].get<bool>());
  EXPECT_TRUE(r["config"]["game"]["schedule"]["safeguard"].get<bool>());
}

void CheckRobustLambda2NeverDecreases(const Json& r) {
  const Json& steps = r["steps"];
  double before = RobustLambda2(r, steps[0]);
  EXPECT_GT(before, 0.0);
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const double now = RobustLambda2(r, steps[k]);
    // Recomputed here; 1e-12 covers only the difference between two
    // eigen-solvers on the same matrix.
    EXPECT_GE(now, before - 1e-12) << "step " << k;
    EXPECT_NEAR(now, steps[k]["follower_value"].get<double>(), 1e-9) << "step " << k;
    // The values the run itself recorded never decrease, exactly.
    EXPECT_GE(steps[k]["follower_value"].get<double>(),
              steps[k - 1]["follower_value"].get<double>())
        << "step " << k;
    before = now;
  }
  EXPECT_GT(steps.back()["follower_value"].get<double>(),
            steps[0]["follower_value"].get<double>());
}

void CheckSafeguardRecords(const Json& r) {
  std::map<std::string, int> counted;
  int halvings = 0;
  for (const auto& s : r["steps"])
    for (const auto& m : s["moves"]) {
      if (m.contains("skipped")) continue;
      const double size = m["move_size"];
      if (size > 0.0) ASSERT_TRUE(m.contains("safeguard")) << "step " << s["step"] << m["player"];
      if (!m.contains("safeguard")) continue;
      const Json& g = m["safeguard"];
      const std::string outcome = g["outcome"];
      ++counted[outcome];
      halvings += g["halvings"].get<int>();
      EXPECT_GE(g["robust_after"].get<double>(), g["robust_before"].get<double>());
      const double factor = g["factor"];
      if (outcome == "accepted") {
        EXPECT_EQ(factor, 1.0);
        EXPECT_EQ(g["halvings"].get<int>(), 0);
        EXPECT_EQ(g["full_step_after"], g["robust_after"]);
      } else if (outcome == "shrunk") {
        EXPECT_EQ(factor, std::ldexp(1.0, -g["halvings"].get<int>()));
        EXPECT_LT(g["full_step_after"].get<double>(), g["robust_before"].get<double>());
      } else {
        ASSERT_EQ(outcome, "rejected");
        EXPECT_EQ(factor, 0.0);
        EXPECT_EQ(size, 0.0);
        EXPECT_EQ(g["robust_after"], g["robust_before"]);
      }
    }
  const Json& sum = r["summary"]["safeguard"];
  for (const char* outcome : {"accepted", "shrunk", "rejected"})
    EXPECT_EQ(sum[outcome].get<int>(), counted[outcome]) << outcome;
  EXPECT_EQ(sum["guarded"].get<int>(),
            counted["accepted"] + counted["shrunk"] + counted["rejected"]);
  EXPECT_EQ(sum["halvings"].get<int>(), halvings);
}

void CheckPlayersMoveOnlyTheirOwnRobots(const Json& r) {
  const auto owners = Owners(r);
  const auto index = RobotIndex(r);
  const Json& steps = r["steps"];
  std::map<std::string, double> max_move;
  for (const auto& p : r["config"]["game"]["players"]) max_move[p["name"]] = p["max_move"];
  std::map<std::string, int> moved_robots;
  for (std::size_t k = 1; k < steps.size(); ++k) {
    // Expected displacement of every robot: the sum of this step's moves.
    std::vector<Eigen::Vector3d> expected(index.size(), Eigen::Vector3d::Zero());
    for (const auto& m : steps[k]["moves"]) {
      if (m.contains("skipped")) continue;
      const auto& mine = owners.at(m["player"]);
      for (auto it = m["move"].begin(); it != m["move"].end(); ++it) {
        EXPECT_TRUE(mine.count(it.key())) << m["player"] << " moved " << it.key() << " at step " << k;
        const Json& d = it.value();
        const Eigen::Vector3d delta(d[0], d[1], d[2]);
        EXPECT_LE(delta.norm(), max_move.at(m["player"]) + 1e-7) << it.key() << " step " << k;
        expected[index.at(it.key())] += delta;
        if (d[0] != 0.0 || d[1] != 0.0) ++moved_robots[m["player"]];
      }
    }
    for (const auto& [id, i] : index) {
      const Eigen::Vector3d change = Position(steps[k], i) - Position(steps[k - 1], i);
      EXPECT_LE((change - expected[i]).norm(), 1e-12) << id << " at step " << k;
    }
  }
  for (const auto& [player, robots] : owners) EXPECT_GT(moved_robots[player], 0) << player;
}

void CheckAltitudesAndTrueMinimumDistances(const Json& r) {
  const auto index = RobotIndex(r);
  std::vector<double> altitude(index.size()), rho_in(index.size());
  std::vector<std::string> layer(index.size());
  for (const auto& l : r["model"]["layers"])
    for (const auto& id : l["robots"]) {
      altitude[index.at(id)] = l["altitude"];
      rho_in[index.at(id)] = l["min_distance"];
      layer[index.at(id)] = l["name"];
    }
  const double rho_cross = r["config"]["model"]["cross_layer"]["min_distance"];
  for (const auto& s : r["steps"])
    for (std::size_t i = 0; i < index.size(); ++i) {
      EXPECT_EQ(Position(s, i)(2), altitude[i]) << "robot " << i << " step " << s["step"];
      for (std::size_t j = i + 1; j < index.size(); ++j) {
        const double rho = layer[i] == layer[j] ? rho_in[i] : rho_cross;
        // The SDP keeps Z′ ≥ ρ² to CSDP's feasibility tolerance (1e-8
        // relative): robots moved in parallel end up within ~1e-8 of ρ.
        EXPECT_GE((Position(s, i) - Position(s, j)).norm(), rho - 1e-7)
            << i << "–" << j << " step " << s["step"];
      }
    }
}

// Robots that no player controls never move, and the run noted each layer
// that has such robots, once.
void CheckUncontrolledRobotsStayFixed(const Json& r) {
  std::set<std::string> owned;
  for (const auto& [player, robots] : Owners(r)) owned.insert(robots.begin(), robots.end());
  const auto index = RobotIndex(r);
  std::size_t layers_with_fixed = 0;
  for (const auto& l : r["model"]["layers"]) {
    bool any = false;
    for (const auto& id : l["robots"]) {
      if (owned.count(id)) continue;
      any = true;
      for (const auto& s : r["steps"])
        EXPECT_EQ(Position(s, index.at(id)), Position(r["steps"][0], index.at(id))) << id;
    }
    layers_with_fixed += any;
  }
  EXPECT_EQ(r["notes"].size(), layers_with_fixed);
}

// Steps and model of two runs of the same config, timings aside, are the
// same bytes.
void CheckIdentical(const Json& first, const Json& second) {
  EXPECT_EQ(WithoutTimings(first["steps"]).dump(), WithoutTimings(second["steps"]).dump());
  EXPECT_EQ(first["model"].dump(), second["model"].dump());
  EXPECT_EQ(first["notes"].dump(), second["notes"].dump());
  EXPECT_EQ(first["config"].dump(), second["config"].dump());
}

class NLayer : public ::testing::TestWithParam<std::string> {};

// One test per example, so that each is run only twice: the checks above on
// the first run, and the second run compared with it.
TEST_P(NLayer, SafeguardedRunKeepsEveryInvariantAndRepeatsExactly) {
  const Json first = RunExample(GetParam()).result;
  {
    SCOPED_TRACE("20 or more robots, linearized, safeguard on, no solver failure");
    CheckSizeAndSetUp(first);
  }
  {
    SCOPED_TRACE("the true robust λ₂ never decreases");
    CheckRobustLambda2NeverDecreases(first);
  }
  {
    SCOPED_TRACE("every guarded move is recorded and counted");
    CheckSafeguardRecords(first);
  }
  {
    SCOPED_TRACE("every player moves only its own robots, each by at most max_move");
    CheckPlayersMoveOnlyTheirOwnRobots(first);
  }
  {
    SCOPED_TRACE("robots nobody controls stay fixed");
    CheckUncontrolledRobotsStayFixed(first);
  }
  {
    SCOPED_TRACE("altitudes fixed, true minimum distances hold");
    CheckAltitudesAndTrueMinimumDistances(first);
  }
  {
    SCOPED_TRACE("a second run gives the same steps");
    CheckIdentical(first, RunExample(GetParam()).result);
  }
}

TEST(NLayerUncontrolled, ALayerNobodyControlsIsNotedOnceBeforeTheRun) {
  Document doc = LoadDocumentFile(ExamplePath("n_layer/four_layers_split.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=2");
  std::vector<std::string> notes;
  int steps_seen_at_note = -1, steps = 0;
  RunOptions options;
  options.on_step = [&](const Json&) { ++steps; };
  options.on_note = [&](const std::string& n) {
    notes.push_back(n);
    steps_seen_at_note = steps;
  };
  const Json r = RunDocument(BuiltRegistry(), doc, options).result;
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(steps_seen_at_note, 0);
  EXPECT_EQ(notes[0],
            "layer relay: no player controls it; its 3 robots (relay.1, relay.2, relay.3) stay "
            "fixed");
  EXPECT_EQ(r["notes"], Json::array({notes[0]}));
}

TEST(NLayerUncontrolled, RobotsOfAControlledLayerLeftOutAreNotedToo) {
  Document doc = LoadDocumentFile(ExamplePath("n_layer/four_layers_split.yaml"));
  ApplyOverride(doc, "game.players[3].controls=[ugv.4, ugv.5]");
  ApplyOverride(doc, "game.schedule.max_steps=1");
  RunOptions options;
  options.on_note = [](const std::string&) {};
  const Json r = RunDocument(BuiltRegistry(), doc, options).result;
  ASSERT_EQ(r["notes"].size(), 2u);
  EXPECT_EQ(r["notes"][1], "layer ugv: no player controls ugv.8, ugv.9, ugv.10; they stay fixed");
}

TEST(NLayerUncontrolled, GigRunSaysSoOnStderr) {
  const std::string out = TempDir("n-layer-note");
  const CommandResult c = RunGig("run " + ExamplePath("n_layer/four_layers_split.yaml") +
                                 " --set game.schedule.max_steps=1 -q -o " + out);
  EXPECT_EQ(c.status, 0) << c.output;
  const std::string expected = "gig: note: layer relay: no player controls it";
  const auto first = c.output.find(expected);
  ASSERT_NE(first, std::string::npos) << c.output;
  EXPECT_EQ(c.output.find(expected, first + 1), std::string::npos) << c.output;
}

// The example with one line changed, as a document named "dup.yaml".
Document WithLine(const std::string& example, const std::string& from, const std::string& to,
                  int& line) {
  std::ifstream in(ExamplePath(example));
  std::stringstream text;
  std::string l;
  line = -1;
  for (int k = 1; std::getline(in, l); ++k) {
    if (line < 0 && l.find(from) != std::string::npos) {
      l.replace(l.find(from), from.size(), to);
      line = k;
    }
    text << l << "\n";
  }
  return LoadDocumentString(text.str(), "dup.yaml");
}

TEST(NLayerBadInput, TwoPlayersControllingOneRobotIsAnErrorBeforeAnySolve) {
  // East also claims ugv.3, which West controls.
  int line = -1;
  Document doc = WithLine("n_layer/four_layers_split.yaml", "controls: [ugv.4,",
                          "controls: [ugv.3, ugv.4,", line);
  ASSERT_GT(line, 0);
  try {
    Compose(BuiltRegistry(), doc);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.path(), "game.players[3].controls");
    EXPECT_NE(what.find("dup.yaml:" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("'ugv.3'"), std::string::npos) << what;
    EXPECT_NE(what.find("'West' (game.players[2].controls, line "), std::string::npos) << what;
    EXPECT_NE(what.find("'East'"), std::string::npos) << what;
  }
}

TEST(NLayerBadInput, GigRunRefusesAPlayerClaimingAnotherPlayersLayer) {
  const std::string out = TempDir("n-layer-dup");
  const CommandResult c = RunGig("run " + ExamplePath("n_layer/three_layers.yaml") +
                                 " --set 'game.players[2].controls=[ugv, uav.2]' -o " + out);
  EXPECT_EQ(c.status, 2) << c.output;
  EXPECT_NE(c.output.find("game.players[2].controls: 'uav.2' is controlled by two players, 'UAVs'"),
            std::string::npos)
      << c.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/run.json"));
}

// Under `paper`, the EDM constraint allows only moves that one affine map
// applies to all robots, fixed ones included; a player whose fixed robots
// span 3-D cannot move at all. In the three-layer example that is every
// player: each sees two other layers at different altitudes.
// In the four-layer example too, including the two UGV groups, each of which
// sees the other group's robots and the UAVs above as fixed.
TEST_P(NLayer, UnderPaperEveryPlayerWhoseFixedRobotsSpan3DIsFrozen) {
  Document doc = LoadDocumentFile(ExamplePath(GetParam()));
  const std::size_t players = doc.root["game"]["players"].size();
  for (std::size_t p = 0; p < players; ++p)
    ApplyOverride(doc, "game.players[" + std::to_string(p) + "].formulation=paper");
  ApplyOverride(doc, "game.schedule.max_steps=4");
  const Json r = RunDocument(BuiltRegistry(), doc, {}).result;
  const auto owners = Owners(r);
  const auto index = RobotIndex(r);
  const int n = static_cast<int>(index.size());
  const Json& start = r["steps"][0];

  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (const auto& [player, mine] : owners) {
    // Independent truth 1: the robots this player does not control span 3-D.
    std::vector<std::size_t> fixed;
    for (const auto& [id, i] : index)
      if (!mine.count(id)) fixed.push_back(i);
    Eigen::MatrixXd centred(fixed.size(), 3);
    for (std::size_t k = 0; k < fixed.size(); ++k) centred.row(k) = Position(start, fixed[k]);
    centred.rowwise() -= centred.colwise().mean();
    EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(centred).rank(), 3) << player;

    // Independent truth 2: any horizontal move of its robots makes the
    // linearised −C Z′ C (Z′ᵢⱼ = Zᵢⱼ + 2(Δᵢ − Δⱼ)ᵀ(xᵢ − xⱼ)) indefinite.
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(n, 3);
      for (const auto& id : mine) delta.row(index.at(id)) << normal(rng), normal(rng), 0.0;
      delta *= 0.01;
      Eigen::MatrixXd z(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Eigen::Vector3d d = Position(start, i) - Position(start, j);
          z(i, j) = d.squaredNorm() + 2.0 * (delta.row(i) - delta.row(j)).dot(d);
        }
      const Eigen::MatrixXd c =
          Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / n);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(-c * z * c, Eigen::EigenvaluesOnly);
      EXPECT_LT(eig.eigenvalues()(0), -1e-8) << player;
    }
  }
  // And the run: every update solved, found no free direction and stayed.
  int updates = 0;
  for (const auto& s : r["steps"])
    for (const auto& m : s["moves"]) {
      if (m.contains("skipped")) continue;
      ++updates;
      EXPECT_EQ(m["status"], "optimal") << m["player"];
      EXPECT_EQ(m["details"]["free_dimensions"].get<int>(), 0) << m["player"];
      EXPECT_EQ(m["move_size"].get<double>(), 0.0) << m["player"];
    }
  EXPECT_GE(updates, static_cast<int>(players));
  EXPECT_EQ(r["steps"].back()["positions"], start["positions"]);
  // Said before the run, once per frozen player, with the fix.
  for (const auto& [player, mine] : owners) {
    int warned = 0;
    for (const Json& note : r["notes"])
      if (note.get<std::string>().find("player '" + player + "': warning: cannot move") == 0 &&
          note.get<std::string>().find("formulation: linearized") != std::string::npos)
        ++warned;
    EXPECT_EQ(warned, 1) << player << "\n" << r["notes"].dump(1);
  }
}

TEST_P(NLayer, AsGivenNoPlayerIsWarnedThatItCannotMove) {
  const Json r = RunDocument(BuiltRegistry(), [&] {
    Document doc = LoadDocumentFile(ExamplePath(GetParam()));
    ApplyOverride(doc, "game.schedule.max_steps=1");
    return doc;
  }(), {}).result;
  for (const Json& note : r["notes"])
    EXPECT_EQ(note.get<std::string>().find("cannot move"), std::string::npos) << note;
}

// `gig run` does not call a run in which every player is frozen
// "converged": it says that nobody moved, and the warnings say why.
TEST(NLayerCli, AFrozenRunIsNotReportedAsConverged) {
  const std::string dir = TempDir("n-layer-frozen");
  std::string sets;
  for (int p = 0; p < 3; ++p) sets += " --set game.players[" + std::to_string(p) + "].formulation=paper";
  const CommandResult r = RunGig("run " + ExamplePath("n_layer/three_layers.yaml") + " -o " + dir + sets);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("(no player moved from the start: not a sign of an equilibrium"));
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("(converged)")));
  EXPECT_THAT(r.output, ::testing::HasSubstr("warning: cannot move"));
  const CommandResult moving = RunGig("run " + ExamplePath("n_layer/three_layers.yaml") + " -o " +
                                      TempDir("n-layer-moving") + " --set game.schedule.max_steps=2");
  ASSERT_EQ(moving.status, 0) << moving.output;
  EXPECT_THAT(moving.output, ::testing::Not(::testing::HasSubstr("no player moved")));
}

INSTANTIATE_TEST_SUITE_P(Examples, NLayer, ::testing::ValuesIn(kExamples),
                         [](const auto& info) {
                           return info.param.find("three") != std::string::npos ? "ThreeLayers"
                                                                                : "FourLayersSplit";
                         });

}  // namespace
}  // namespace gig::testing
