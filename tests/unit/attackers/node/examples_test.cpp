// The examples of examples/attacks/, run, and checked from run.json against
// this test's own brute force: own weights from the recorded positions (the
// example's weight written out), own network of what remains, own λ₂.
//   node_case3(_naive, _anticipating).yaml  the worst loss of one robot
//                            recorded at every step is the least over every
//                            robot it may remove; the secure design keeps
//                            more under it and pays for it without attack;
//                            operators anticipating the loss itself keep more
//                            than the naive design under it.
//   cost_budget.yaml         the recorded attack is the least over every
//                            affordable set, fits the budget, and is not the
//                            heaviest links that fit, which leave more.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../../../integration/run_helpers.h"
#include "gig/mas/mas_game.h"
#include "random_networks.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using mas::AttackGraph;
using mas::Link;
using mas::testing::ReferenceRemaining;

struct Recorded {
  std::vector<std::string> ids;
  std::vector<Link> links;  // ids' indices, protected flags
  Json steps;
};

// The robot ids and links of the run's model, from its own plugin.
Recorded RunAndRead(const std::string& example) {
  const RunReport run = RunExample(example);
  Composition c = Compose(BuiltRegistry(), LoadDocumentFile(ExamplePath(example)));
  const auto& model = std::dynamic_pointer_cast<mas::MasGame>(c.game)->model();
  return {model.robot_ids(), model.links(), run.result["steps"]};
}

int IdIndex(const Recorded& r, const std::string& id) {
  return static_cast<int>(std::find(r.ids.begin(), r.ids.end(), id) - r.ids.begin());
}

// The network at a recorded step, weights f of distance or of its square.
AttackGraph NetworkAt(const Recorded& r, const Json& step, const std::function<double(double)>& f,
                      bool of_distance, Eigen::MatrixXd& x) {
  const auto n = static_cast<Eigen::Index>(r.ids.size());
  x.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) x(i, c) = step["positions"][i][c].get<double>();
  AttackGraph g;
  g.num_robots = static_cast<int>(n);
  g.links = &r.links;
  g.weights.resize(static_cast<Eigen::Index>(r.links.size()));
  for (std::size_t k = 0; k < r.links.size(); ++k) {
    const double d2 = (x.row(r.links[k].i) - x.row(r.links[k].j)).squaredNorm();
    g.weights(static_cast<Eigen::Index>(k)) = f(of_distance ? std::sqrt(d2) : d2);
  }
  for (int i = 0; i < g.num_robots; ++i) g.present.push_back(i);
  return g;
}

TEST(AttackExamples, NodeCase3SecureKeepsMoreThanNaiveUnderTheWorstLossOfOneRobot) {
  // f(d) = δ^((c₁ − d)/(c₁ − c₂)), d the distance, δ = 0.1, c₁ = 1, c₂ = 1.2.
  const auto f = [](double d) { return std::pow(0.1, (1.0 - d) / (1.0 - 1.2)); };
  double worst[3] = {0, 0, 0}, intact[3] = {0, 0, 0};
  const char* files[3] = {"attacks/node_case3.yaml", "attacks/node_case3_naive.yaml",
                          "attacks/node_case3_anticipating.yaml"};
  for (int e = 0; e < 3; ++e) {
    SCOPED_TRACE(files[e]);
    const Recorded r = RunAndRead(files[e]);
    ASSERT_EQ(r.steps.size(), 71u);
    for (std::size_t s : {std::size_t{0}, std::size_t{35}, r.steps.size() - 1}) {
      const Json& step = r.steps[s];
      Eigen::MatrixXd x;
      const AttackGraph g = NetworkAt(r, step, f, true, x);
      double least = std::numeric_limits<double>::infinity();
      for (int v = 0; v < g.num_robots; ++v)
        if (r.ids[v] != "ugv.3" && r.ids[v] != "ugv.4")
          least = std::min(least, ReferenceRemaining(g, {}, {v}));
      const double recorded = step["follower_value"].get<double>();
      EXPECT_NEAR(recorded, least, 1e-9) << "step " << s;
      const Json& robots = step["follower_action"]["robots"];
      ASSERT_EQ(robots.size(), 1u);
      EXPECT_NEAR(ReferenceRemaining(g, {}, {IdIndex(r, robots[0].get<std::string>())}), recorded, 1e-9);
    }
    worst[e] = r.steps.back()["follower_value"].get<double>();
    intact[e] = r.steps.back()["lambda2"].get<double>();
  }
  EXPECT_GT(worst[0], 3.0 * worst[1]);  // secure keeps more under the attack
  EXPECT_GT(intact[1], intact[0]);      // and pays for it without one
  EXPECT_GT(worst[2], 3.0 * worst[1]);  // anticipating the loss keeps more than naive
}

TEST(AttackExamples, CostBudgetTheCheapestAttackIsNotTheHeaviestLinksThatFit) {
  // case 1's weight: f(d) = δ^((c₁ − d)/(c₁ − c₂)), d the squared distance, δ = 0.1, c₁ = 2, c₂ = 6.
  const auto f = [](double d) { return std::pow(0.1, (2.0 - d) / (2.0 - 6.0)); };
  const Recorded r = RunAndRead("attacks/cost_budget.yaml");
  const double budget = 3.0, per_robot = 2.5;
  const Json& step = r.steps.back();
  Eigen::MatrixXd x;
  const AttackGraph g = NetworkAt(r, step, f, false, x);
  std::vector<double> link_cost;
  for (const Link& l : r.links) link_cost.push_back(0.5 + (x.row(l.i) - x.row(l.j)).norm());
  // Every affordable set of cuttable links and robots, by recursion.
  std::vector<std::pair<bool, int>> items;
  for (int k = 0; k < static_cast<int>(r.links.size()); ++k)
    if (!r.links[k].is_protected) items.emplace_back(false, k);
  for (int v = 0; v < g.num_robots; ++v) items.emplace_back(true, v);
  double least = std::numeric_limits<double>::infinity();
  std::vector<int> cut, removed;
  std::function<void(std::size_t, double)> walk = [&](std::size_t first, double cost) {
    least = std::min(least, ReferenceRemaining(g, cut, removed));
    for (std::size_t i = first; i < items.size(); ++i) {
      const double c = items[i].first ? per_robot : link_cost[items[i].second];
      if (cost + c > budget + 1e-9 * budget) continue;
      (items[i].first ? removed : cut).push_back(items[i].second);
      walk(i + 1, cost + c);
      (items[i].first ? removed : cut).pop_back();
    }
  };
  walk(0, 0.0);
  const double recorded = step["follower_value"].get<double>();
  EXPECT_NEAR(recorded, least, 1e-9);
  // The recorded attack fits the budget and leaves its value.
  std::vector<int> attack_links, attack_robots;
  double cost = 0.0;
  for (const Json& pair : step["follower_action"]["links"]) {
    const int a = IdIndex(r, pair[0].get<std::string>()), b = IdIndex(r, pair[1].get<std::string>());
    for (int k = 0; k < static_cast<int>(r.links.size()); ++k)
      if ((r.links[k].i == a && r.links[k].j == b) || (r.links[k].i == b && r.links[k].j == a)) {
        attack_links.push_back(k);
        cost += link_cost[k];
      }
  }
  for (const Json& id : step["follower_action"]["robots"]) {
    attack_robots.push_back(IdIndex(r, id.get<std::string>()));
    cost += per_robot;
  }
  EXPECT_LE(cost, budget + 1e-9);
  EXPECT_NEAR(ReferenceRemaining(g, attack_links, attack_robots), recorded, 1e-9);
  // The heaviest links, one after the other while they fit.
  std::vector<int> order;
  for (const auto& [robot, k] : items)
    if (!robot) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return g.weights(a) > g.weights(b); });
  std::vector<int> heaviest;
  double spent = 0.0;
  for (int k : order)
    if (spent + link_cost[k] <= budget) {
      heaviest.push_back(k);
      spent += link_cost[k];
    }
  ASSERT_FALSE(heaviest.empty());
  std::sort(heaviest.begin(), heaviest.end());
  std::sort(attack_links.begin(), attack_links.end());
  EXPECT_TRUE(attack_links != heaviest || !attack_robots.empty());
  EXPECT_GT(ReferenceRemaining(g, heaviest, {}), recorded + 1e-6);
}

}  // namespace
}  // namespace gig::testing
