// The exact attacker's disconnection rule (disconnecting_cut.h, docs/model.md
// §1b) against brute force: bridges and detours against removing each edge
// and searching the rest; the attack on graphs with bridges (random graphs
// with trees hung on them, paths, stars, random trees: every edge a bridge),
// ψ = 1 and 2, against enumeration and against the test's own enumeration
// with its own Laplacian, eigen-solver and BFS; a connected cut that ties
// with 0 before the first bridge, which the rule must leave to the search.
#include "disconnecting_cut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>

#include "link_detours.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

struct Graph {
  int n = 0;
  std::vector<Link> links;
  std::vector<double> w;
  void Add(int i, int j, double x) {
    links.push_back({std::min(i, j), std::max(i, j), LinkKind::kInLayer, false});
    w.push_back(x);
  }
};

// The test's own shortest path between a and b avoiding edge `skip` (+∞ when none).
double RefShortestPath(const Graph& g, int a, int b, int skip) {
  std::vector<double> dist(g.n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[a] = 0.0;
  q.emplace(0.0, a);
  while (!q.empty()) {
    const auto [d, v] = q.top();
    q.pop();
    if (d > dist[v]) continue;
    for (size_t k = 0; k < g.links.size(); ++k) {
      if (static_cast<int>(k) == skip) continue;
      const Link& l = g.links[k];
      if (l.i != v && l.j != v) continue;
      const int u = l.i == v ? l.j : l.i;
      if (d + 1.0 / g.w[k] < dist[u]) {
        dist[u] = d + 1.0 / g.w[k];
        q.emplace(dist[u], u);
      }
    }
  }
  return dist[b];
}

// A connected random geometric graph with a random tree hung on some of its
// robots (every tree link a bridge), links numbered in random order.
Graph RandomGraphWithBridges(std::mt19937& rng, int core, int hanging) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Graph g;
  g.n = core + hanging;
  std::vector<std::pair<double, double>> at(core);
  for (auto& p : at) p = {u(rng), u(rng)};
  std::vector<std::tuple<int, int, double>> all;
  for (int i = 0; i < core; ++i)
    for (int j = i + 1; j < core; ++j) {
      const double d = std::hypot(at[i].first - at[j].first, at[i].second - at[j].second);
      if (j == i + 1 || d < 0.4) all.emplace_back(i, j, std::exp(-2.0 * d));
    }
  for (int v = core; v < g.n; ++v)  // each hanging robot joins an earlier robot
    all.emplace_back(static_cast<int>(rng() % static_cast<unsigned>(v)), v, 0.2 + u(rng));
  std::shuffle(all.begin(), all.end(), rng);
  for (const auto& [i, j, x] : all) g.Add(i, j, x);
  return g;
}

CutGraph CutGraphOf(const Graph& g, std::vector<int> candidates = {}) {
  CutGraph c;
  c.num_robots = g.n;
  c.links = &g.links;
  c.weights = Eigen::Map<const Eigen::VectorXd>(g.w.data(), static_cast<Eigen::Index>(g.w.size()));
  if (candidates.empty())
    for (int k = 0; k < static_cast<int>(g.links.size()); ++k) candidates.push_back(k);
  c.candidates = candidates;
  return c;
}

TEST(LinkDetours, BridgesAndDetoursAreThoseOfRemovingEachEdge) {
  std::mt19937 rng(31);
  int bridges = 0, others = 0;
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    Graph g = RandomGraphWithBridges(rng, 6 + static_cast<int>(rng() % 10), static_cast<int>(rng() % 5));
    if (trial % 4 == 0) g.Add(0, 1, 0.5);  // a parallel link
    if (trial % 5 == 0) g.Add(2, 2, 0.5);  // a loop
    std::vector<WeightedEdge> edges;
    for (size_t k = 0; k < g.links.size(); ++k) edges.push_back({g.links[k].i, g.links[k].j, g.w[k]});
    const LinkDetours d = Detours(g.n, edges);
    ASSERT_TRUE(d.connected);
    // The tree's bound is a lower bound on λ₂ (and not a vacuous one).
    std::vector<std::pair<int, int>> pairs;
    for (const Link& l : g.links) pairs.emplace_back(l.i, l.j);
    const double lambda2 = testing::RefLambda2(testing::RefLaplacian(g.n, pairs, g.w));
    EXPECT_LE(d.lambda2_lower_bound, lambda2 * (1.0 + 1e-12));
    EXPECT_GT(d.lambda2_lower_bound, 0.0);
    worst_ratio = std::max(worst_ratio, lambda2 / d.lambda2_lower_bound);
    for (size_t k = 0; k < edges.size(); ++k) {
      const double shortest = RefShortestPath(g, edges[k].a, edges[k].b, static_cast<int>(k));
      SCOPED_TRACE("trial " + std::to_string(trial) + " edge " + std::to_string(k));
      EXPECT_EQ(std::isinf(d.detour[k]), std::isinf(shortest));  // bridge iff no detour
      if (std::isinf(shortest)) {
        ++bridges;
      } else {
        EXPECT_GE(d.detour[k], shortest * (1.0 - 1e-12));  // a path, so no shorter than the shortest
        ++others;
      }
    }
  }
  EXPECT_GT(bridges, 40);
  EXPECT_GT(others, 200);
  EXPECT_LT(worst_ratio, 1e3);
  // Disconnected: said so.
  EXPECT_FALSE(Detours(4, {{0, 1, 1.0}, {2, 3, 1.0}}).connected);
}

// The test's own exact attack: every k-subset valued by its own Laplacian and
// eigen-solver, disconnecting subsets (its own BFS) at 0, and the tie rule of
// cut_search.h: the lexicographically first within 1e-12 of the least.
struct Reference {
  std::vector<int> links;
  double value = 0.0;
  bool disconnects = false;
};
Reference RefAttack(const Graph& g, const std::vector<int>& candidates, int k) {
  std::vector<std::pair<std::vector<int>, double>> values;
  ForEachSubset(candidates, k, [&](const std::vector<int>& s) {
    std::vector<std::pair<int, int>> edges;
    std::vector<double> w;
    for (size_t e = 0; e < g.links.size(); ++e) {
      if (std::find(s.begin(), s.end(), static_cast<int>(e)) != s.end()) continue;
      edges.emplace_back(g.links[e].i, g.links[e].j);
      w.push_back(g.w[e]);
    }
    const bool apart = testing::RefComponents(g.n, edges) > 1;
    values.emplace_back(s, apart ? 0.0 : testing::RefLambda2(testing::RefLaplacian(g.n, edges, w)));
  });
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [s, v] : values) least = std::min(least, v);
  for (const auto& [s, v] : values)
    if (v <= least + 1e-12 * std::max(1.0, std::abs(least))) {
      // ForEachSubset is lexicographic: the first tie wins.
      Reference r{s, v, v == 0.0};
      return r;
    }
  return {};
}

// Options with the rule on at every size, the resolvent too, dense values.
constexpr BranchAndBoundOptions kRuleAlways{0, 0, std::numeric_limits<int>::max()};

void ExpectAsReference(const Graph& g, const std::vector<int>& candidates, int k, long* shortcuts) {
  const CutGraph c = CutGraphOf(g, candidates);
  const Reference ref = RefAttack(g, candidates, k);
  const CutResult bb = ExactCut(c, k, CutSearch::kBranchAndBound, kRuleAlways);
  const CutResult en = ExactCut(c, k, CutSearch::kEnumerate, kRuleAlways);
  EXPECT_EQ(bb.links, ref.links);
  EXPECT_EQ(en.links, ref.links);
  EXPECT_EQ(bb.value, en.value);
  EXPECT_EQ(bb.disconnects, ref.disconnects);
  EXPECT_EQ(en.disconnects, ref.disconnects);
  if (ref.disconnects) EXPECT_EQ(bb.value, 0.0);
  else EXPECT_NEAR(bb.value, ref.value, 1e-9);
  EXPECT_EQ(bb.subsets_evaluated + bb.subsets_pruned, bb.subsets);
  if (bb.eigen_solves == 0) ++*shortcuts;
}

// On a path of unit links rooted at its middle the bound is 1/S, S the sum of
// the distances over the longer half, against λ₂ = 2(1 − cos(π/n)).
TEST(LinkDetours, TheTreeBoundOnAPathIsItsClosedForm) {
  for (int n : {2, 3, 8, 9, 40}) {
    std::vector<WeightedEdge> edges;
    for (int v = 1; v < n; ++v) edges.push_back({v - 1, v, 1.0});
    const LinkDetours d = Detours(n, edges);
    double longest_half = 0.0;  // 1 + 2 + … + ⌈(n − 1)/2⌉
    for (int k = 1; k <= n / 2; ++k) longest_half += k;
    SCOPED_TRACE(n);
    EXPECT_NEAR(d.lambda2_lower_bound, 1.0 / longest_half, 1e-15);
    EXPECT_LE(d.lambda2_lower_bound, 2.0 * (1.0 - std::cos(M_PI / n)) * (1.0 + 1e-12));  // tight at n = 3
    for (double x : d.detour) EXPECT_TRUE(std::isinf(x));
  }
}

// The inertia test against the test's own eigen-solver, just below and just
// above λ₂, on connected graphs (λ₃ > λ₂ by far more than the steps) and a
// disconnected one (λ₂ = 0: never above t > 0).
TEST(DisconnectingCut, InertiaSaysWhetherLambda2IsAboveT) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 30; ++trial) {
    const Graph g = RandomGraphWithBridges(rng, 8 + static_cast<int>(rng() % 30), static_cast<int>(rng() % 4));
    std::vector<WeightedEdge> edges;
    std::vector<std::pair<int, int>> pairs;
    for (size_t k = 0; k < g.links.size(); ++k) {
      edges.push_back({g.links[k].i, g.links[k].j, g.w[k]});
      pairs.emplace_back(g.links[k].i, g.links[k].j);
    }
    const double lambda2 = testing::RefLambda2(testing::RefLaplacian(g.n, pairs, g.w));
    SCOPED_TRACE("trial " + std::to_string(trial) + " lambda2 " + std::to_string(lambda2));
    EXPECT_TRUE(Lambda2Above(g.n, edges, lambda2 * (1.0 - 1e-6)));
    EXPECT_FALSE(Lambda2Above(g.n, edges, lambda2 * (1.0 + 1e-6)));
    EXPECT_TRUE(Lambda2Above(g.n, edges, 1e-9));
  }
  EXPECT_FALSE(Lambda2Above(4, {{0, 1, 1.0}, {2, 3, 1.0}}, 1e-9));
}

TEST(DisconnectingCut, RandomGraphsWithBridgesAreTheBruteForceAttack) {
  std::mt19937 rng(2027);
  long shortcuts = 0, cases = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Graph g = RandomGraphWithBridges(rng, 6 + static_cast<int>(rng() % 6),
                                           trial % 6 == 0 ? 0 : 1 + static_cast<int>(rng() % 3));
    std::vector<int> candidates;
    for (int e = 0; e < static_cast<int>(g.links.size()); ++e)
      if (trial % 3 != 0 || rng() % 2 == 0) candidates.push_back(e);
    for (int k = 1; k <= 2 && k <= static_cast<int>(candidates.size()); ++k) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " psi " + std::to_string(k));
      ExpectAsReference(g, candidates, k, &shortcuts);
      ++cases;
    }
  }
  EXPECT_GT(cases, 100);
  EXPECT_GT(shortcuts, cases / 2);  // the rule decides most of them
}

TEST(DisconnectingCut, PathsStarsAndTreesCutTheirFirstLinks) {
  std::mt19937 rng(5);
  long shortcuts = 0, cases = 0;
  for (int n = 3; n <= 9; ++n) {
    Graph path, star, tree;
    path.n = star.n = tree.n = n;
    for (int v = 1; v < n; ++v) {
      path.Add(v - 1, v, 0.3 + 0.1 * v);
      star.Add(0, v, 1.0);  // equal weights: every cut ties
      tree.Add(static_cast<int>(rng() % static_cast<unsigned>(v)), v, 0.5 + 0.1 * static_cast<double>(rng() % 5));
    }
    for (const Graph* g : {&path, &star, &tree})
      for (int k = 1; k <= 2; ++k) {
        SCOPED_TRACE("n " + std::to_string(n) + " psi " + std::to_string(k));
        std::vector<int> all;
        for (int e = 0; e < n - 1; ++e) all.push_back(e);
        ExpectAsReference(*g, all, k, &shortcuts);
        const CutResult bb = ExactCut(CutGraphOf(*g), k, CutSearch::kBranchAndBound, kRuleAlways);
        EXPECT_EQ(bb.links, std::vector<int>(all.begin(), all.begin() + k));  // every link a bridge
        EXPECT_EQ(bb.eigen_solves, 0);
        ++cases;
      }
  }
  EXPECT_EQ(shortcuts, cases);
}

// Two clusters joined by a link of weight 1 (link 0) and one of weight 1e-13,
// and a robot hanging on a bridge (the last link). Cutting link 0 leaves
// λ₂ ≈ 1e-14, a tie with the bridge's 0 that comes first: the rule must not
// decide (its bound cannot exclude link 0), and the search finds link 0.
TEST(DisconnectingCut, AConnectedCutThatTiesWithZeroBeforeTheBridgeWins) {
  Graph g;
  g.n = 7;
  g.Add(0, 3, 1.0);
  g.Add(0, 1, 1.0);
  g.Add(1, 2, 1.0);
  g.Add(0, 2, 1.0);
  g.Add(3, 4, 1.0);
  g.Add(4, 5, 1.0);
  g.Add(3, 5, 1.0);
  g.Add(2, 5, 1e-13);
  g.Add(5, 6, 0.8);
  const CutGraph c = CutGraphOf(g);
  EXPECT_FALSE(FirstDisconnectingCut(c, 1, 1e-12 + 1e-9 * 10));
  long shortcuts = 0;
  ExpectAsReference(g, c.candidates, 1, &shortcuts);
  EXPECT_EQ(shortcuts, 0);
  const CutResult bb = ExactCut(c, 1, CutSearch::kBranchAndBound, kRuleAlways);
  EXPECT_EQ(bb.links, std::vector<int>{0});
  EXPECT_FALSE(bb.disconnects);
  EXPECT_LT(bb.value, 1e-12);
}

TEST(DisconnectingCut, ADisconnectedNetworkCutsItsFirstCandidatesAtZero) {
  Graph g;
  g.n = 6;
  g.Add(0, 1, 1.0);
  g.Add(1, 2, 1.0);
  g.Add(0, 2, 1.0);
  g.Add(3, 4, 1.0);
  g.Add(4, 5, 1.0);
  g.Add(3, 5, 1.0);
  for (int k = 1; k <= 2; ++k) {
    const CutResult bb = ExactCut(CutGraphOf(g, {1, 2, 4}), k, CutSearch::kBranchAndBound, kRuleAlways);
    const std::vector<int> first = k == 1 ? std::vector<int>{1} : std::vector<int>{1, 2};
    EXPECT_EQ(bb.links, first);
    EXPECT_EQ(bb.value, 0.0);
    EXPECT_TRUE(bb.disconnects);
    EXPECT_EQ(bb.eigen_solves, 0);
  }
  EXPECT_TRUE(Disconnects(CutGraphOf(g), {}));
}

// Below kDisconnectMinRobots (the default options) nothing changes: the
// values are the dense solver's, a disconnecting cut's too.
TEST(DisconnectingCut, SmallNetworksKeepTheDenseValues) {
  Graph g;
  g.n = 4;
  g.Add(0, 1, 1.0);
  g.Add(1, 2, 1.0);
  g.Add(0, 2, 1.0);
  g.Add(2, 3, 0.7);
  const CutResult bb = ExactCut(CutGraphOf(g), 1, CutSearch::kBranchAndBound);
  EXPECT_EQ(bb.links, std::vector<int>{3});
  EXPECT_FALSE(bb.disconnects);
  EXPECT_GT(bb.eigen_solves, 0);
  EXPECT_NEAR(bb.value, 0.0, 1e-12);
}

// Negative weights (a leader's linearised ones) are no graph: no rule.
TEST(DisconnectingCut, NegativeWeightsAreNotAGraphLaplacian) {
  Graph g;
  g.n = 3;
  g.Add(0, 1, 1.0);
  g.Add(1, 2, -0.1);
  EXPECT_FALSE(IsGraphLaplacian(CutGraphOf(g)));
  g.w[1] = 0.0;
  EXPECT_TRUE(IsGraphLaplacian(CutGraphOf(g)));
  EXPECT_TRUE(Disconnects(CutGraphOf(g), {}));  // weight 0 is no link
}

// Lambda2After by Lanczos (forced at this size) against the dense solve:
// within 1e-12 of the Laplacian's scale s = max(1, 2 max degree) and 1e-10
// relative. Both solvers are accurate to a few 1e-16 s (Lanczos stops at
// 1e-13 relative on 1/(λ + 1e-3 s), i.e. about 1e-16 s on λ), and the
// networks' λ₂ is at least 1e-3 s here, so the two bounds leave room for
// rounding only. A cut that disconnects gives 0 by both (the rule).
TEST(SparseLambda2, LanczosValuesAreTheDenseOnesToTheLaplaciansRounding) {
  std::mt19937 rng(99);
  constexpr int kMax = std::numeric_limits<int>::max();
  const BranchAndBoundOptions lanczos{kMax, kMax, 0}, dense{kMax, kMax, kMax}, rule{kMax, 0, 0};
  double worst = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const Graph g = RandomGraphWithBridges(rng, 150 + 50 * trial, 2);
    const CutGraph c = CutGraphOf(g);
    double scale = 0.0;
    {
      Eigen::VectorXd degree = Eigen::VectorXd::Zero(g.n);
      for (size_t k = 0; k < g.links.size(); ++k) {
        degree(g.links[k].i) += g.w[k];
        degree(g.links[k].j) += g.w[k];
      }
      scale = std::max(1.0, 2.0 * degree.maxCoeff());
    }
    for (int cut = 0; cut < 3; ++cut) {
      std::vector<int> links;  // a random connected cut of 1–2 links
      while (static_cast<int>(links.size()) <= cut % 2) {
        const int k = static_cast<int>(rng() % g.links.size());
        std::vector<int> with = links;
        with.push_back(k);
        if (!Disconnects(c, with) && std::find(links.begin(), links.end(), k) == links.end())
          links.push_back(k);
      }
      const double a = Lambda2After(c, links, lanczos), b = Lambda2After(c, links, dense);
      SCOPED_TRACE("trial " + std::to_string(trial) + " lanczos " + std::to_string(a) + " dense " +
                   std::to_string(b));
      ASSERT_GT(b, 1e-3 * scale);
      EXPECT_LE(std::abs(a - b), 1e-12 * scale);
      EXPECT_LE(std::abs(a - b), 1e-10 * b);
      worst = std::max(worst, std::abs(a - b) / b);
    }
    // The robots hung on bridges: cutting the last link of one disconnects.
    int bridge = -1;
    for (int k = 0; k < static_cast<int>(g.links.size()); ++k)
      if (g.links[k].j >= 150 + 50 * trial) bridge = k;
    ASSERT_GE(bridge, 0);
    if (Disconnects(c, {bridge})) {
      EXPECT_EQ(Lambda2After(c, {bridge}, rule), 0.0);
      EXPECT_LE(std::abs(Lambda2After(c, {bridge}, lanczos)), 1e-12 * scale);  // without the rule
    }
  }
  EXPECT_LT(worst, 1e-10);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::mas
