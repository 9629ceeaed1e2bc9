// The robot attacker's searches (robot_search.h) against brute force on
// random multi-layer networks of 6–30 robots: continuous weights, weights in
// {1, 2} (ties), sparse networks that removals disconnect, a cut vertex;
// ψ = 1, 2, 3, every robot or a random part of them a candidate. The branch
// and bound, with or without a hint, returns enumeration's set and value;
// the value is the least λ₂ over every ψ-subset by the test's own Laplacian
// and eigen-solver, and the returned set achieves it; greedy is never better.
#include "robot_search.h"

#include <gtest/gtest.h>

#include <limits>

#include "cut_search.h"
#include "mixed_search.h"
#include "random_networks.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

double ReferenceBest(const AttackGraph& g, int k) {
  double best = std::numeric_limits<double>::infinity();
  ForEachSubset(g.robot_candidates, k, [&](const std::vector<int>& s) {
    best = std::min(best, testing::ReferenceRemaining(g, {}, s));
  });
  return best;
}

TEST(RobotSearch, BranchAndBoundAndEnumerationFindTheBruteForceOptimumOnRandomNetworks) {
  std::mt19937 rng(2424);
  int networks = 0, cases = 0, disconnected = 0, greedy_worse = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const testing::RandomNetwork net = testing::MakeRandomNetwork(rng, trial % 4);
    AttackGraph g = testing::GraphOf(net);
    if (trial % 3 == 1) {  // a random part of the robots are candidates
      std::vector<int> part;
      for (int r : g.robot_candidates)
        if (rng() % 3 != 0) part.push_back(r);
      g.robot_candidates = part;
    }
    ++networks;
    for (int budget = 1; budget <= 3; ++budget) {
      const int m = static_cast<int>(g.robot_candidates.size());
      // ψ = 3 where the brute force stays small (C(m, 3) ≤ 1,500): the suite stays fast.
      if (m < budget || (budget == 3 && Binomial(m, 3) > 1500)) continue;
      SCOPED_TRACE("trial " + std::to_string(trial) + " n " + std::to_string(net.n) + " ψ " +
                   std::to_string(budget));
      const RemovalResult enumerated = ExactRobotRemoval(g, budget, RemovalSearch::kEnumerate);
      const RemovalResult bb = ExactRobotRemoval(g, budget);
      const RemovalResult greedy = GreedyRobotRemoval(g, budget);
      const double reference = ReferenceBest(g, budget);
      EXPECT_NEAR(enumerated.value, reference, 1e-9);
      EXPECT_NEAR(bb.value, reference, 1e-9);
      EXPECT_EQ(bb.attack.robots, enumerated.attack.robots);
      EXPECT_EQ(bb.subsets_evaluated + bb.subsets_pruned, bb.subsets);
      // A random hint (any ψ candidates) and a nonsense one change nothing.
      AttackGraph hinted = g, bad = g;
      std::vector<int> pool = g.robot_candidates;
      std::shuffle(pool.begin(), pool.end(), rng);
      hinted.hint.assign(pool.begin(), pool.begin() + budget);
      bad.hint = {-1, 1000};
      for (const AttackGraph* search : {&hinted, &bad}) {
        const RemovalResult h = ExactRobotRemoval(*search, budget);
        EXPECT_EQ(h.attack.robots, bb.attack.robots);
        EXPECT_EQ(h.value, bb.value);
      }
      ASSERT_EQ(static_cast<int>(bb.attack.robots.size()), budget);
      // The returned set achieves the value, recomputed independently.
      EXPECT_NEAR(testing::ReferenceRemaining(g, {}, bb.attack.robots), bb.value, 1e-9);
      EXPECT_NEAR(testing::ReferenceRemaining(g, {}, greedy.attack.robots), greedy.value, 1e-9);
      EXPECT_GE(greedy.value, bb.value - 1e-12);
      greedy_worse += greedy.value > bb.value + 1e-9;
      disconnected += reference < 1e-9;
      ++cases;
    }
  }
  EXPECT_GE(networks, 100);
  EXPECT_GT(cases, 300);
  EXPECT_GT(disconnected, 20);   // some attacks disconnect what remains
  EXPECT_GT(greedy_worse, 0);    // and greedy is not always optimal
  std::printf("networks %d, cases %d, disconnected %d, greedy worse %d\n", networks, cases,
              disconnected, greedy_worse);
}

}  // namespace
}  // namespace gig::mas

namespace gig::mas {
namespace GIG_TEST_LOCAL {

// Tiny networks, up to removing every robot: fewer than two robots left
// have λ₂ = 0 by convention, and the searches agree with brute force there.
TEST(RobotSearch, TinyNetworksUpToRemovingEveryRobot) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 40; ++trial) {
    testing::RandomNetwork net = testing::MakeRandomNetwork(rng, trial % 4, 2, 5);
    const AttackGraph g = testing::GraphOf(net);
    for (int budget = 0; budget <= net.n; ++budget) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " n " + std::to_string(net.n) + " ψ " +
                   std::to_string(budget));
      const RemovalResult bb = ExactRobotRemoval(g, budget);
      const RemovalResult en = ExactRobotRemoval(g, budget, RemovalSearch::kEnumerate);
      EXPECT_EQ(bb.attack.robots, en.attack.robots);
      EXPECT_NEAR(bb.value, ReferenceBest(g, budget), 1e-9);
      EXPECT_GE(GreedyRobotRemoval(g, budget).value, bb.value - 1e-12);
    }
  }
}

}  // namespace
}  // namespace gig::mas

namespace gig::mas {
namespace GIG_TEST_LOCAL {

// A network with one robot or none left (the others lost before): every
// search returns λ₂ = 0 and removes what it can.
TEST(RobotSearch, NetworksWithOneRobotOrNoneLeft) {
  std::mt19937 rng(3);
  const testing::RandomNetwork net = testing::MakeRandomNetwork(rng, 0, 6, 6);
  for (int left = 0; left <= 1; ++left) {
    AttackGraph g = testing::GraphOf(net);
    g.present.resize(static_cast<std::size_t>(left));
    g.robot_candidates = g.present;
    for (std::size_t k = 0; k < net.links.size(); ++k)
      if (net.links[k].i >= left || net.links[k].j >= left) g.weights(static_cast<Eigen::Index>(k)) = 0.0;
    for (int budget = 0; budget <= 2; ++budget) {
      EXPECT_EQ(ExactRobotRemoval(g, budget).value, 0.0);
      EXPECT_EQ(ExactRobotRemoval(g, budget).attack.robots.size(), static_cast<std::size_t>(std::min(budget, left)));
      EXPECT_EQ(GreedyRobotRemoval(g, budget).value, 0.0);
    }
    CostedGraph c{g, std::vector<double>(net.links.size(), 1.0), std::vector<double>(6, 1.0), 2.0};
    EXPECT_EQ(ExactMixedAttack(c).value, 0.0);
  }
}

}  // namespace
}  // namespace gig::mas
