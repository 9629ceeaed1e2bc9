// The cost attacker's search (mixed_search.h) against brute force on random
// multi-layer networks of 6–30 robots: links and robots in one budget, costs
// per link kind, per length and per robot (never unit costs only), budgets
// affording 1 to about 4 items. The brute force tries every subset of the
// candidate items whose costs fit (links at removed robots included), with
// the test's own Laplacian; branch and bound returns enumeration's set, its
// value is the brute-force least λ₂, the set fits the budget and achieves it.
#include "mixed_search.h"

#include <gtest/gtest.h>

#include <limits>

#include "random_networks.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

struct BruteForce {
  const CostedGraph& g;
  std::vector<std::pair<bool, int>> items;  // (robot?, index)
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> cut, removed;

  void Run(std::size_t first, double cost) {
    best = std::min(best, testing::ReferenceRemaining(g.graph, cut, removed));
    for (std::size_t i = first; i < items.size(); ++i) {
      const auto [robot, k] = items[i];
      const double c = robot ? g.robot_cost[k] : g.link_cost[k];
      if (cost + c > g.budget + 1e-9 * std::max(1.0, g.budget)) continue;
      (robot ? removed : cut).push_back(k);
      Run(i + 1, cost + c);
      (robot ? removed : cut).pop_back();
    }
  }
};

TEST(MixedSearch, BranchAndBoundAndEnumerationFindTheBruteForceOptimumUnderCostBudgets) {
  std::mt19937 rng(77);
  int networks = 0, with_robots = 0, with_links = 0, both = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const testing::RandomNetwork net = testing::MakeRandomNetwork(rng, trial % 4);
    CostedGraph g;
    g.graph = testing::GraphOf(net);
    // At most 10 candidate links and 6 candidate robots, drawn at random.
    std::shuffle(g.graph.link_candidates.begin(), g.graph.link_candidates.end(), rng);
    std::shuffle(g.graph.robot_candidates.begin(), g.graph.robot_candidates.end(), rng);
    g.graph.link_candidates.resize(std::min<std::size_t>(10, g.graph.link_candidates.size()));
    g.graph.robot_candidates.resize(std::min<std::size_t>(6, g.graph.robot_candidates.size()));
    std::sort(g.graph.link_candidates.begin(), g.graph.link_candidates.end());
    std::sort(g.graph.robot_candidates.begin(), g.graph.robot_candidates.end());
    // Costs: per kind, per length, per robot; sometimes equal (ties in cost).
    const double per_link = trial % 5 == 0 ? 1.0 : 0.5 + 0.1 * static_cast<double>(rng() % 10);
    const double cross = trial % 3 == 0 ? per_link : per_link + 0.5;
    const double per_length = trial % 2 == 0 ? 0.0 : 0.3;
    for (const Link& l : net.links) {
      const double length = (net.positions.row(l.i) - net.positions.row(l.j)).norm();
      g.link_cost.push_back((l.kind == LinkKind::kCrossLayer ? cross : per_link) + per_length * length);
    }
    g.robot_cost.assign(static_cast<std::size_t>(net.n), 1.0 + 0.25 * static_cast<double>(rng() % 8));
    g.budget = 1.0 + 0.5 * static_cast<double>(rng() % 6);
    SCOPED_TRACE("trial " + std::to_string(trial) + " n " + std::to_string(net.n) + " budget " +
                 std::to_string(g.budget));
    const MixedResult enumerated = ExactMixedAttack(g, RemovalSearch::kEnumerate);
    const MixedResult bb = ExactMixedAttack(g);
    BruteForce brute{g, {}};
    for (int k : g.graph.link_candidates) brute.items.emplace_back(false, k);
    for (int r : g.graph.robot_candidates) brute.items.emplace_back(true, r);
    brute.Run(0, 0.0);
    EXPECT_NEAR(enumerated.value, brute.best, 1e-9);
    EXPECT_NEAR(bb.value, brute.best, 1e-9);
    EXPECT_EQ(bb.attack, enumerated.attack);
    EXPECT_LE(bb.sets_evaluated, enumerated.sets_evaluated);
    // The set returned fits the budget and leaves the value, recomputed.
    double cost = 0.0;
    for (int k : bb.attack.links) cost += g.link_cost[k];
    for (int r : bb.attack.robots) cost += g.robot_cost[r];
    EXPECT_LE(cost, g.budget + 1e-9);
    EXPECT_NEAR(bb.cost, cost, 1e-12);
    EXPECT_NEAR(testing::ReferenceRemaining(g.graph, bb.attack.links, bb.attack.robots), bb.value, 1e-9);
    ++networks;
    with_robots += !bb.attack.robots.empty();
    with_links += !bb.attack.links.empty();
    both += !bb.attack.robots.empty() && !bb.attack.links.empty();
  }
  EXPECT_GE(networks, 100);
  // Both kinds of item win somewhere, and sometimes together.
  EXPECT_GT(with_robots, 5);
  EXPECT_GT(with_links, 5);
  EXPECT_GT(both, 0);
  std::printf("networks %d, robots in %d, links in %d, both %d\n", networks, with_robots, with_links, both);
}

}  // namespace
}  // namespace gig::mas
