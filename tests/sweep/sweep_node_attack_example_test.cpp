// examples/sweep/node_attack.yaml, naive against secure (anticipating the
// loss of one robot) over 10 generated networks paired by seed, both
// assessed by node-exact, run with 5 steps instead of 15: its paired
// summary is recomputed from sweep.csv with the test's own formulas
// (paired_example_check.h), and every point's recorded worst loss of one
// robot is the least λ₂ over every robot's removal, computed here from the
// run's recorded weights with a dense eigensolver.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <filesystem>
#include <limits>

#include "gig/game.h"
#include "paired_example_check.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

// λ₂ of the weighted Laplacian of the links of `run` among the robots other
// than `lost`, the weights those of its last step.
double Lambda2Without(const Json& run, int lost) {
  const Json& ids = run["model"]["robots"];
  const Json& weights = run["steps"].back()["weights"];
  const int n = static_cast<int>(ids.size());
  std::vector<int> at(n, -1);
  for (int i = 0, k = 0; i < n; ++i)
    if (i != lost) at[i] = k++;
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(n - 1, n - 1);
  auto index = [&](const Json& id) {
    return static_cast<int>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  };
  const Json& links = run["model"]["links"];
  for (std::size_t k = 0; k < links.size(); ++k) {
    const int a = at[index(links[k]["robots"][0])], b = at[index(links[k]["robots"][1])];
    if (a < 0 || b < 0) continue;
    const double w = weights[k].get<double>();
    lap(a, a) += w;
    lap(b, b) += w;
    lap(a, b) -= w;
    lap(b, a) -= w;
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lap, Eigen::EigenvaluesOnly).eigenvalues()(1);
}

TEST(SweepNodeAttackExample, NaiveAgainstSecureUnderTheLossOfOneRobotRecomputedFromTheRows) {
  const std::string dir = TempDir("sweep-node-attack-example");
  RunPairedExampleInFiveSteps("node_attack.yaml", dir);
  if (HasFatalFailure()) return;

  ExpectPairedStatisticsOfTheRows(dir + "/out", {"value", "follower_value", "steps", "wall_seconds"}, 10, 5);

  // Every point: the secure design anticipates node-exact, both are assessed
  // by it, and the recorded attack is the worst loss of one robot.
  std::size_t points = 0, secure = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/out/points")) {
    SCOPED_TRACE(entry.path().string());
    const Json run = Json::parse(ReadText(entry.path().string() + "/run.json"));
    EXPECT_EQ(run["config"]["assess"]["plugin"], "node-exact");
    const Json& anticipates = run["config"]["game"]["players"][0]["anticipates"];
    if (anticipates.is_object()) {
      EXPECT_EQ(anticipates["follower"]["plugin"], "node-exact");
      ++secure;
    }
    const Json& last = run["steps"].back();
    double least = std::numeric_limits<double>::infinity();
    const int n = static_cast<int>(run["model"]["robots"].size());
    for (int v = 0; v < n; ++v) least = std::min(least, Lambda2Without(run, v));
    EXPECT_NEAR(last["follower_value"].get<double>(), least, 1e-9);
    const Json& robots = last["follower_action"]["robots"];
    ASSERT_EQ(robots.size(), 1u);
    const Json& ids = run["model"]["robots"];
    const int removed = static_cast<int>(std::find(ids.begin(), ids.end(), robots[0]) - ids.begin());
    EXPECT_NEAR(Lambda2Without(run, removed), least, 1e-9);
    ++points;
  }
  EXPECT_EQ(points, 20u);
  EXPECT_EQ(secure, 10u);
  // The robot attacker's words: ψ robots lost, not links cut.
  EXPECT_EQ(Json::parse(ReadText(dir + "/out/sweep.json"))["follower_words"], "after the worst loss of 1 robot");
  std::filesystem::remove_all(dir);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::testing
