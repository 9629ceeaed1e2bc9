// Realised attacks run from the example files and from case 1 with events
// added: the paper's case 4 (GPS spoofing, §6.B), robot failure, jamming.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <set>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

RunReport RunWith(const std::string& example, const std::vector<std::string>& overrides) {
  Document doc = LoadDocumentFile(ExamplePath(example));
  for (const auto& o : overrides) ApplyOverride(doc, o);
  return RunDocument(BuiltRegistry(), doc, RunOptions{});
}

// Each example is run once for the whole suite.
const RunReport& Cached(const std::string& example) {
  static std::map<std::string, RunReport>* runs = new std::map<std::string, RunReport>();
  auto it = runs->find(example);
  if (it == runs->end()) it = runs->emplace(example, RunExample(example)).first;
  return it->second;
}

double At(const Json& result, int step, const std::string& key) {
  return result["steps"][step][key].get<double>();
}

// The players that do not control `robot` (layer names in `controls`).
std::set<std::string> OtherPlayers(const Json& result, const std::string& robot) {
  const std::string layer = robot.substr(0, robot.find('.'));
  std::set<std::string> out;
  for (const auto& p : result["config"]["game"]["players"]) {
    bool controls = false;
    for (const auto& c : p["controls"]) controls = controls || c == layer || c == robot;
    if (!controls) out.insert(p["name"].get<std::string>());
  }
  return out;
}

// The paper's connectivity curve is λ₂ under the worst single cut (case 1
// converges to its 1.4); the case-4 checks are on that value.
const char* kCurve = "follower_value";

class Case4 : public ::testing::TestWithParam<const char*> {
 protected:
  static const RunReport& Case1() {
    return Cached("paper/case1.yaml");
  }
};

TEST_P(Case4, ConnectivityDropsWhenTheSpoofingStartsAndRisesAtTheOtherPlayersFirstUpdate) {
  const Json& r = Cached(GetParam()).result;
  EXPECT_EQ(r["summary"]["solver_failures"].get<int>(), 0);
  ASSERT_EQ(r["events"].size(), 1u);
  const Json& e = r["events"][0];
  const int start = e["start"].get<int>(), end = e["end"].get<int>();
  ASSERT_EQ(e["robots"].size(), 1u);
  const std::string robot = e["robots"][0];
  EXPECT_LT(At(r, start, kCurve), At(r, start - 1, kCurve));
  // The spoofed robot is recorded as such exactly inside the window.
  for (const auto& s : r["steps"]) {
    const int k = s["step"].get<int>();
    const bool inside = k >= start && k <= end;
    EXPECT_EQ(s["spoofed"].size(), inside ? 1u : 0u) << "step " << k;
    EXPECT_EQ(s["active_events"].size(), inside ? 1u : 0u) << "step " << k;
  }
  // The first update inside the window of a player that does not control
  // the spoofed robot raises the connectivity.
  const std::set<std::string> others = OtherPlayers(r, robot);
  int first = -1;
  for (int k = start; k <= end && first < 0; ++k)
    for (const auto& m : r["steps"][k]["moves"])
      if (others.count(m["player"]) && m.contains("value")) first = k;
  ASSERT_GT(first, 0) << "no other player updates inside the window";
  EXPECT_GT(At(r, first, kCurve), At(r, first - 1, kCurve)) << "step " << first;
  // The spoofed robot moved by the offsets only: x grew by ≤ 0.2 per
  // attacked step, y and z unchanged.
  const auto& ids = r["model"]["robots"];
  int i = 0;
  while (ids[i] != robot) ++i;
  for (int k = start; k <= end; ++k) {
    const double dx = r["steps"][k]["positions"][i][0].get<double>() -
                      r["steps"][k - 1]["positions"][i][0].get<double>();
    EXPECT_GE(dx, 0.0);
    EXPECT_LE(dx, 0.2);
    EXPECT_EQ(r["steps"][k]["positions"][i][1], r["steps"][k - 1]["positions"][i][1]);
  }
}

TEST_P(Case4, RunReportsTheResilienceFiguresFromItsOwnSteps) {
  const Json& r = Cached(GetParam()).result;
  const Json& e = r["events"][0];
  const int start = e["start"].get<int>(), end = e["end"].get<int>();
  const Json& res = e["resilience"];
  const double before = At(r, start - 1, "lambda2");
  EXPECT_EQ(res["value_before"].get<double>(), before);
  double least = INFINITY, deficit = 0.0;
  for (int k = start; k <= end; ++k) {
    least = std::min(least, At(r, k, "lambda2"));
    deficit += std::max(0.0, before - At(r, k, "lambda2"));
  }
  EXPECT_EQ(res["value_min"].get<double>(), least);
  EXPECT_NEAR(res["deficit"].get<double>(), deficit, 1e-12);
  int back = -1;
  for (int k = end + 1; k < static_cast<int>(r["steps"].size()) && back < 0; ++k)
    if (At(r, k, "lambda2") >= 0.95 * before) back = k - start;
  if (back < 0)
    EXPECT_TRUE(res["steps_to_recover"].is_null());
  else
    EXPECT_EQ(res["steps_to_recover"].get<int>(), back);
}

// Restoring the spoofed robot to its pre-attack position on detection, the
// network recovers to within 5 % of case 1's final value under attack. (With
// recover: reboot it settles elsewhere: see docs/model.md.)
TEST_P(Case4, WithRestoreItRecoversToWithinFivePercentOfCase1) {
  const RunReport run = RunWith(GetParam(), {"events[0].recover=restore"});
  const double case1 = Case1().result["summary"][kCurve].get<double>();
  const double got = run.result["summary"][kCurve].get<double>();
  EXPECT_GE(got, 0.95 * case1) << "case 1: " << case1;
  EXPECT_EQ(run.result["summary"]["solver_failures"].get<int>(), 0);
}

INSTANTIATE_TEST_SUITE_P(PaperCase4, Case4,
                         ::testing::Values("paper/case4.yaml", "paper/case4_uav.yaml",
                                           "paper/case4b.yaml"),
                         [](const auto& info) {
                           std::string n = info.param;
                           n = n.substr(n.find('/') + 1);
                           n = n.substr(0, n.find('.'));
                           return n;
                         });

TEST(Case4Uav, SpoofsTheUavThePaperCallsAgent7AndTheOtherPlayerUpdatesAtStep12) {
  const Json& r = Cached("paper/case4_uav.yaml").result;
  EXPECT_EQ(r["events"][0]["robots"][0], "uav.1");
  EXPECT_GT(At(r, 12, kCurve), At(r, 11, kCurve));
}

// λ₂ of the robots other than `lost`, from the recorded positions and the
// paper's weight written out (δ = 0.1, c₁ = 2, c₂ = 6 as in case 1).
double ReducedLambda2(const Json& result, const Json& step, const std::string& lost,
                      const std::set<std::pair<std::string, std::string>>& cut = {}) {
  const auto& ids = result["model"]["robots"];
  std::vector<std::string> keep;
  for (const auto& id : ids)
    if (id != lost) keep.push_back(id);
  auto index = [&](const std::string& id, const std::vector<std::string>& in) {
    for (size_t i = 0; i < in.size(); ++i)
      if (in[i] == id) return static_cast<int>(i);
    return -1;
  };
  const int n = static_cast<int>(keep.size());
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (const auto& link : result["model"]["links"]) {
    const std::string a = link["robots"][0], b = link["robots"][1];
    if (a == lost || b == lost || cut.count({a, b}) || cut.count({b, a})) continue;
    const auto& pa = step["positions"][index(a, ids.get<std::vector<std::string>>())];
    const auto& pb = step["positions"][index(b, ids.get<std::vector<std::string>>())];
    double d = 0;
    for (int c = 0; c < 3; ++c) d += std::pow(pa[c].get<double>() - pb[c].get<double>(), 2);
    const double w = std::pow(0.1, (2.0 - d) / (2.0 - 6.0));
    const int i = index(a, keep), j = index(b, keep);
    l(i, i) += w;
    l(j, j) += w;
    l(i, j) -= w;
    l(j, i) -= w;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(l, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

TEST(RobotFailure, TheGameGoesOnWithTheOtherRobots) {
  const RunReport run = RunWith("paper/case1.yaml",
                                {"game.schedule.max_steps=10",
                                 "events=[{plugin: robot-failure, start: 3, robot: ugv.6}]"});
  const Json& r = run.result;
  EXPECT_EQ(r["events"][0]["robots"], Json::array({"ugv.6"}));
  EXPECT_TRUE(r["events"][0]["end"].is_null());
  const int lost = 7;  // ugv.6 in the model's order
  for (const auto& s : r["steps"]) {
    const int k = s["step"].get<int>();
    if (k < 3) {
      EXPECT_TRUE(s["failed"].empty());
      continue;
    }
    EXPECT_EQ(s["failed"], Json::array({"ugv.6"}));
    EXPECT_EQ(s["components"].get<int>(), 1);
    EXPECT_GT(s["lambda2"].get<double>(), 0.0);
    EXPECT_NEAR(s["lambda2"].get<double>(), ReducedLambda2(r, s, "ugv.6"), 1e-9) << "step " << k;
    // Nobody moves the lost robot, and the recorded worst cut is a link of
    // the others.
    EXPECT_EQ(s["positions"][lost], r["steps"][2]["positions"][lost]);
    for (const auto& link : s["follower_action"])
      for (const auto& id : link) EXPECT_NE(id, "ugv.6");
    if (s["follower_value"].is_number()) {
      std::set<std::pair<std::string, std::string>> cut;
      for (const auto& link : s["follower_action"])
        cut.insert({link[0].get<std::string>(), link[1].get<std::string>()});
      EXPECT_NEAR(s["follower_value"].get<double>(), ReducedLambda2(r, s, "ugv.6", cut), 1e-9);
    }
  }
}

TEST(Jamming, CutsTheAttackersBestResponseForItsDuration) {
  const RunReport run = RunWith(
      "paper/case1.yaml",
      {"game.schedule.max_steps=8",
       "events=[{plugin: jamming, name: jam, start: 3, duration: 2, "
       "attacker: {plugin: jamming-exact, budget: 1}}]"});
  const Json& r = run.result;
  const Json& steps = r["steps"];
  // The cut is the worst single cut of the network as step 2 left it; step
  // 3 has no update (P1 every 2, P2 every 4), so its λ₂ is step 2's λ₂
  // under that attack.
  EXPECT_EQ(r["events"][0]["links"], steps[2]["follower_action"]);
  EXPECT_EQ(steps[3]["jammed"], steps[2]["follower_action"]);
  EXPECT_EQ(steps[4]["jammed"], steps[2]["follower_action"]);
  EXPECT_TRUE(steps[5]["jammed"].empty());
  EXPECT_NEAR(steps[3]["lambda2"].get<double>(), steps[2]["follower_value"].get<double>(), 1e-12);
  EXPECT_EQ(steps[3]["active_events"], Json::array({"jam"}));
  EXPECT_TRUE(steps[5]["active_events"].empty());
}

TEST(Jamming, ForGoodKeepsTheLinksCutAndTheAttackerLooksElsewhere) {
  const RunReport run = RunWith(
      "paper/case1.yaml", {"game.schedule.max_steps=6",
                           "events=[{plugin: jamming, start: 3, "
                           "attacker: {plugin: jamming-exact, budget: 1}}]"});
  const Json& r = run.result;
  EXPECT_TRUE(r["events"][0]["end"].is_null());
  const Json cut = r["steps"][2]["follower_action"];
  for (int k = 3; k <= 6; ++k) {
    const Json& s = r["steps"][k];
    EXPECT_EQ(s["jammed"], cut) << "step " << k;
    // A jammed link is gone: no attacker cuts it again.
    EXPECT_NE(s["follower_action"], cut) << "step " << k;
  }
  bool recorded = false;
  for (const auto& p : r["plugins"]) recorded = recorded || p["name"] == "jamming";
  EXPECT_TRUE(recorded);
}

TEST(Events, DynamicsDoesNotStopAtAFixedPointBeforeAnEventIsDone) {
  // Case 1 with a tolerance so loose that it is a fixed point at once; the
  // spoofing at step 20 must still happen and be undone.
  const RunReport run = RunWith("paper/case4b.yaml", {"game.schedule.tolerance=10",
                                                      "events[0].start=20"});
  const Json& r = run.result;
  EXPECT_GE(r["summary"]["steps"].get<int>(), 26);
  EXPECT_EQ(r["steps"][22]["spoofed"].size(), 1u);
}

}  // namespace
}  // namespace gig::testing
