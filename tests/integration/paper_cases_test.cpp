// The paper's case studies 1 and 2 (§6.A), run from the example files
// themselves, compared with the paper's printed results.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <set>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using Positions = std::map<std::string, Eigen::Vector2d>;

Positions FinalPositions(const Json& result) {
  Positions p;
  const Json& robots = result["model"]["robots"];
  const Json& last = result["steps"].back()["positions"];
  for (std::size_t i = 0; i < robots.size(); ++i)
    p[robots[i].get<std::string>()] = {last[i][0].get<double>(), last[i][1].get<double>()};
  return p;
}

// Largest per-robot distance after the best common translation (least
// squares: the mean difference), and that translation.
double ShapeError(const Positions& got, const Positions& paper) {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  for (const auto& [id, q] : paper) shift += q - got.at(id);
  shift /= static_cast<double>(paper.size());
  double worst = 0.0;
  for (const auto& [id, q] : paper) worst = std::max(worst, (got.at(id) + shift - q).norm());
  return worst;
}

// The paper's case-1 final positions (§6.A), except UGV 5: its printed value
// (1.55, −0.29) is a copy of case 2's; the equilibrium has it at (2.92, −0.10).
const Positions kPaperCase1 = {
    {"uav.1", {1.88, -0.13}}, {"uav.2", {1.88, 0.87}},  {"ugv.1", {0.94, -0.85}},
    {"ugv.2", {0.94, 0.65}},  {"ugv.3", {1.60, -0.10}}, {"ugv.4", {2.26, 0.65}},
    {"ugv.5", {2.92, -0.10}}, {"ugv.6", {2.92, 1.40}}};

const Positions kPaperCase2 = {
    {"uav.1", {1.06, 0.59}}, {"uav.2", {2.06, 0.59}},  {"ugv.1", {0.05, 0.58}},
    {"ugv.2", {1.55, 1.45}}, {"ugv.3", {1.05, 0.58}},  {"ugv.4", {2.05, 0.58}},
    {"ugv.5", {1.55, -0.29}}, {"ugv.6", {3.05, 0.58}}};

class PaperCases : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    case1_ = new RunReport(RunExample("paper/case1.yaml"));
    case2_ = new RunReport(RunExample("paper/case2.yaml"));
  }
  static void TearDownTestSuite() {
    delete case1_;
    delete case2_;
  }
  static RunReport* case1_;
  static RunReport* case2_;
};
RunReport* PaperCases::case1_ = nullptr;
RunReport* PaperCases::case2_ = nullptr;

TEST_F(PaperCases, Case1RobustConnectivityMatchesThePaper) {
  const Json& s = case1_->result["summary"];
  EXPECT_EQ(s["solver_failures"].get<int>(), 0);
  const double attacked = s["follower_value"].get<double>();
  EXPECT_GE(attacked, 1.38);
  EXPECT_LE(attacked, 1.48);
  EXPECT_GT(s["lambda2"].get<double>(), attacked);
}

TEST_F(PaperCases, Case1NetworkStaysConnectedWithoutBridges) {
  // The UGV triangles hang together by ugv.3–ugv.4 only within the UGV
  // layer, but every UAV–UGV link bypasses it: the whole network has no
  // bridge, which is why no single cut can disconnect it.
  for (const auto& step : case1_->result["steps"]) {
    EXPECT_EQ(step["components"].get<int>(), 1) << "step " << step["step"];
    EXPECT_TRUE(step["bridges"].empty()) << "step " << step["step"];
  }
}

TEST_F(PaperCases, Case1ConvergesWithinTwoPercentByStep40) {
  const Json& steps = case1_->result["steps"];
  const double final_value = steps.back()["follower_value"].get<double>();
  const double at40 = steps[40]["follower_value"].get<double>();
  ASSERT_EQ(steps[40]["step"].get<int>(), 40);
  EXPECT_LE(std::abs(at40 - final_value), 0.02 * final_value);
}

TEST_F(PaperCases, Case1FinalPositionsEqualThePaperUpToTranslation) {
  EXPECT_LE(ShapeError(FinalPositions(case1_->result), kPaperCase1), 0.05);
}

TEST_F(PaperCases, Case2FinalPositionsEqualThePaperUpToTranslation) {
  EXPECT_EQ(case2_->result["summary"]["solver_failures"].get<int>(), 0);
  EXPECT_LE(ShapeError(FinalPositions(case2_->result), kPaperCase2), 0.05);
}

TEST_F(PaperCases, Case2EquilibriumDiffersFromCase1) {
  // Non-uniqueness (paper Theorem 3): the two equilibria are different
  // configurations, not one configuration translated.
  EXPECT_GT(ShapeError(FinalPositions(case2_->result), kPaperCase1), 0.3);
  EXPECT_GT(std::abs(case2_->result["summary"]["lambda2"].get<double>() -
                     case1_->result["summary"]["lambda2"].get<double>()),
            0.1);
}

// Invariants of every step of both runs: only the moving player's robots
// move, by at most max_move; altitudes stay; the TRUE minimum distances hold.
void CheckStepInvariants(const Json& result) {
  const Json& robots = result["model"]["robots"];
  const Json& steps = result["steps"];
  auto layer_of = [](const std::string& id) { return id.substr(0, id.find('.')); };
  const std::map<std::string, std::string> owner{{"uav", "P1"}, {"ugv", "P2"}};
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const Json& before = steps[k - 1]["positions"];
    const Json& after = steps[k]["positions"];
    std::set<std::string> moved;
    for (const auto& m : steps[k]["moves"])
      if (!m.contains("skipped")) moved.insert(m["player"].get<std::string>());
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string id = robots[i].get<std::string>();
      Eigen::Vector3d a(before[i][0], before[i][1], before[i][2]);
      Eigen::Vector3d b(after[i][0], after[i][1], after[i][2]);
      EXPECT_EQ(a(2), b(2)) << "altitude changed for " << id << " at step " << k;
      if (!moved.count(owner.at(layer_of(id))))
        EXPECT_EQ((a - b).norm(), 0.0) << id << " moved at step " << k << " without its player";
      EXPECT_LE((a - b).norm(), 0.2 + 1e-7) << id << " at step " << k;
    }
    for (std::size_t i = 0; i < robots.size(); ++i)
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const std::string a = robots[i], b = robots[j];
        const double rho = layer_of(a) == layer_of(b) ? 1.0 : 1.2;
        Eigen::Vector3d pa(after[i][0], after[i][1], after[i][2]);
        Eigen::Vector3d pb(after[j][0], after[j][1], after[j][2]);
        EXPECT_GE((pa - pb).norm(), rho - 1e-7) << a << "–" << b << " at step " << k;
      }
  }
}

TEST_F(PaperCases, EveryStepKeepsTheConstraints) {
  CheckStepInvariants(case1_->result);
  CheckStepInvariants(case2_->result);
}

TEST(PaperCaseRuns, TwoRunsOfTheSameConfigGiveTheSameResults) {
  RunReport a = RunExample("paper/case1.yaml");
  RunReport b = RunExample("paper/case1.yaml");
  EXPECT_EQ(a.result["steps"].back()["positions"], b.result["steps"].back()["positions"]);
  EXPECT_EQ(a.result["summary"]["follower_value"], b.result["summary"]["follower_value"]);
}

}  // namespace
}  // namespace gig::testing
