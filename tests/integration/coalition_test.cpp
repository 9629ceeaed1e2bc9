// The attack coalition (attackers/coalition, plugin attack-coalition) on the
// paper's case 1 with two jammers: case 1's (any one unprotected link) and one
// of the UAV–UGV links (examples/games_in_games/coalition_*.yaml). At every
// recorded step, against truth computed here from the run's own record (the
// model's links and the step's link weights, a Laplacian assembled here and
// Eigen's eigen-solver, nothing of the plugin's search):
//   - team_value is the least λ₂ over every pair of cuts, one per jammer;
//   - at the Nash outcome, neither jammer lowers λ₂ by any other cut of its
//     own, the other's cut held;
//   - the follower's recorded value is its rule's, and both are recorded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gig/engine.h"
#include "gig/error.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using Cut = std::vector<int>;

// The network as run.json records it: robots, links and their kinds.
struct RecordedNetwork {
  int robots = 0;
  std::vector<std::pair<int, int>> ends;
  std::vector<bool> cross_layer, is_protected;
  std::map<std::pair<std::string, std::string>, int> index;  // by robot ids
};

RecordedNetwork NetworkOf(const Json& model) {
  RecordedNetwork n;
  std::map<std::string, int> robot;
  for (const auto& id : model["robots"]) robot[id.get<std::string>()] = n.robots++;
  for (const auto& l : model["links"]) {
    const std::string a = l["robots"][0], b = l["robots"][1];
    n.index[{a, b}] = static_cast<int>(n.ends.size());
    n.ends.emplace_back(robot.at(a), robot.at(b));
    n.cross_layer.push_back(l["kind"] == "cross-layer");
    n.is_protected.push_back(l["protected"].get<bool>());
  }
  return n;
}

// λ₂ of the recorded network with weights `w`, without the links of `cut`.
double Lambda2Without(const RecordedNetwork& n, const std::vector<double>& w, const Cut& cut) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n.robots, n.robots);
  for (std::size_t k = 0; k < n.ends.size(); ++k) {
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    const auto [i, j] = n.ends[k];
    L(i, i) += w[k];
    L(j, j) += w[k];
    L(i, j) -= w[k];
    L(j, i) -= w[k];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(L, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);  // ascending
}

// A jammer's candidates (ψ = 1: its actions are its candidates alone):
// unprotected links of weight > 0, all of them or the cross-layer ones.
std::vector<int> Candidates(const RecordedNetwork& n, const std::vector<double>& w,
                            bool cross_layer_only) {
  std::vector<int> out;
  for (std::size_t k = 0; k < n.ends.size(); ++k)
    if (!n.is_protected[k] && w[k] > 0.0 && (!cross_layer_only || n.cross_layer[k]))
      out.push_back(static_cast<int>(k));
  return out;
}

Cut LinksOf(const RecordedNetwork& n, const Json& described) {
  Cut out;
  for (const auto& l : described)
    out.push_back(n.index.at({l[0].get<std::string>(), l[1].get<std::string>()}));
  return out;
}

Cut Union(Cut a, const Cut& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}

double Tolerance(double value) { return 1e-9 * std::max(1.0, std::abs(value)); }

Json RunCoalition(const std::string& rule, int steps) {
  Document doc = LoadDocumentFile(ExamplePath("games_in_games/coalition_" + rule + ".yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=" + std::to_string(steps));
  return RunDocument(BuiltRegistry(), doc, {}).result;
}

// Every check of the file's header, at every recorded step of `result`.
void CheckEveryStep(const Json& result, const std::string& rule) {
  ASSERT_EQ(result["summary"]["solver_failures"], 0) << result["summary"].dump();
  const RecordedNetwork n = NetworkOf(result["model"]);
  const Json& steps = result["steps"];
  ASSERT_GE(steps.size(), 3u);
  int nash_above_team = 0;
  for (const Json& step : steps) {
    SCOPED_TRACE("step " + std::to_string(step["step"].get<int>()));
    const std::vector<double> w = step["weights"];
    const Json& d = step["follower_details"];
    ASSERT_TRUE(d.is_object()) << step.dump();
    EXPECT_EQ(d["rule"], rule);
    const std::vector<int> any = Candidates(n, w, false), cross = Candidates(n, w, true);
    ASSERT_EQ(d["members"].size(), 2u);

    // Team: brute force over every pair (a cut of each jammer).
    double brute = std::numeric_limits<double>::infinity();
    for (int a : any)
      for (int b : cross) brute = std::min(brute, Lambda2Without(n, w, Union({a}, {b})));
    const double team = d["team_value"];
    EXPECT_NEAR(team, brute, Tolerance(brute));
    const Cut team_cut = Union(LinksOf(n, d["team_actions"][0]), LinksOf(n, d["team_actions"][1]));
    EXPECT_NEAR(Lambda2Without(n, w, team_cut), team, Tolerance(team));

    // Nash: each jammer's cut is its best response to the other's.
    EXPECT_EQ(d["nash_converged"], true) << d.dump();
    const Cut first = LinksOf(n, d["nash_actions"][0]), second = LinksOf(n, d["nash_actions"][1]);
    const double nash = d["nash_value"];
    EXPECT_NEAR(Lambda2Without(n, w, Union(first, second)), nash, Tolerance(nash));
    for (int a : any)
      EXPECT_GE(Lambda2Without(n, w, Union({a}, second)), nash - Tolerance(nash))
          << "the first jammer gains by cutting link " << a << " alone";
    for (int b : cross)
      EXPECT_GE(Lambda2Without(n, w, Union(first, {b})), nash - Tolerance(nash))
          << "the second jammer gains by cutting link " << b << " alone";
    EXPECT_LE(team, nash + Tolerance(nash));
    nash_above_team += nash > team + Tolerance(team);

    // The response is its rule's outcome.
    const double chosen = rule == "team" ? team : nash;
    EXPECT_NEAR(step["follower_value"].get<double>(), chosen, Tolerance(chosen));
    EXPECT_NEAR(Lambda2Without(n, w, LinksOf(n, step["follower_action"])), chosen,
                Tolerance(chosen));
  }
  ::testing::Test::RecordProperty("nash_above_team_" + rule, nash_above_team);
}

TEST(AttackCoalition, TeamIsTheJointWorstCaseAndNashNoJammerGainsAlone) {
  CheckEveryStep(RunCoalition("team", 6), "team");
}

TEST(AttackCoalition, UnderTheNashRuleTheOperatorsAnticipateTheNashOutcome) {
  CheckEveryStep(RunCoalition("nash", 6), "nash");
}

// Errors name the key path inside the coalition.
void ExpectComposeError(const std::string& override_, const std::string& path,
                        const std::string& message) {
  Document doc = LoadDocumentFile(ExamplePath("games_in_games/coalition_team.yaml"));
  ApplyOverride(doc, override_);
  try {
    Compose(BuiltRegistry(), doc);
    FAIL() << "composed with " << override_;
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(AttackCoalition, ErrorsNameTheMembersKeyPath) {
  const std::string follower = "game.players[0].anticipates.follower";
  ExpectComposeError(follower + ".attackers[1]={plugin: no-such-jammer}",
                     follower + ".attackers[1].plugin", "no-such-jammer");
  // 12 cross-layer links, none protected.
  ExpectComposeError(follower + ".attackers[1].budget=13", follower + ".attackers[1].budget",
                     "expected an integer ≤ 12");
  ExpectComposeError(follower + ".attackers[0].search=fastest", follower + ".attackers[0].search",
                     "fastest");
  ExpectComposeError(follower + ".attackers=[{plugin: jamming-exact}]", follower + ".attackers",
                     "at least two attackers");
}

}  // namespace
}  // namespace gig::testing
