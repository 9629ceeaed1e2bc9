// The exact search (cut_search.h) against enumeration on random weighted
// graphs: ψ = 1, 2, 3, continuous weights, weights from {1, 2} (many ties),
// equal weights on symmetric graphs (repeated λ₂), disconnected graphs, all
// candidates or a random part, with and without a hint (a warm start). The
// branch and bound must return enumeration's cut and a bit-equal value, and
// that value must be the least λ₂ by an independent reference eigen-solve.
#include "cut_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

struct Instance {
  int n;
  std::vector<Link> links;
  Eigen::VectorXd weights;
};

Instance RandomInstance(std::mt19937& rng, int kind) {
  const int n = 5 + static_cast<int>(rng() % 5);
  Instance g{n, {}, {}};
  std::vector<double> w;
  auto add = [&](int i, int j, double x) {
    g.links.push_back({i, j, LinkKind::kInLayer, false});
    w.push_back(x);
  };
  std::uniform_real_distribution<double> u(0.05, 2.0);
  std::bernoulli_distribution coin(0.55);
  switch (kind % 4) {
    case 0:  // continuous weights
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (j == i + 1 || coin(rng)) add(i, j, u(rng));
      break;
    case 1:  // weights 1 or 2: many equal cut values
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (j == i + 1 || coin(rng)) add(i, j, 1.0 + static_cast<double>(rng() % 2));
      break;
    case 2:  // a cycle or a complete graph, unit weights: λ₂ repeated
      if (rng() % 2 == 0) {
        for (int i = 0; i < n; ++i) add(std::min(i, (i + 1) % n), std::max(i, (i + 1) % n), 1.0);
      } else {
        for (int i = 0; i < n; ++i)
          for (int j = i + 1; j < n; ++j) add(i, j, 1.0);
      }
      break;
    default:  // two components (λ₂ = 0 before any cut)
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if ((i < n / 2) == (j < n / 2) && (j == i + 1 || coin(rng))) add(i, j, u(rng));
      break;
  }
  g.weights = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  return g;
}

// The least λ₂ over every ψ-subset, by the test's own Laplacian and solver.
double ReferenceOptimum(const CutGraph& g, int budget) {
  double best = std::numeric_limits<double>::infinity();
  ForEachSubset(g.candidates, budget, [&](const std::vector<int>& s) {
    std::vector<std::pair<int, int>> edges;
    std::vector<double> w;
    for (size_t k = 0; k < g.links->size(); ++k) {
      if (std::find(s.begin(), s.end(), static_cast<int>(k)) != s.end()) continue;
      edges.emplace_back((*g.links)[k].i, (*g.links)[k].j);
      w.push_back(g.weights(static_cast<Eigen::Index>(k)));
    }
    best = std::min(best, testing::RefLambda2(testing::RefLaplacian(g.num_robots, edges, w)));
  });
  return best;
}

// The graph of an instance, every link a candidate, or (drop_one_in > 0)
// each dropped with probability 1/drop_one_in.
CutGraph GraphOf(const Instance& inst, std::mt19937& rng, int drop_one_in) {
  CutGraph g;
  g.num_robots = inst.n;
  g.links = &inst.links;
  g.weights = inst.weights;
  for (int k = 0; k < static_cast<int>(inst.links.size()); ++k)
    if (drop_one_in == 0 || rng() % drop_one_in != 0) g.candidates.push_back(k);
  return g;
}

// The branch and bound's result is enumeration's, bit for bit, and its
// counts add up.
void ExpectEnumerationsCut(const CutResult& bb, const CutResult& enumerated) {
  EXPECT_EQ(bb.links, enumerated.links);
  EXPECT_EQ(bb.value, enumerated.value);
  EXPECT_EQ(bb.subsets_evaluated + bb.subsets_pruned, bb.subsets);
}

TEST(CutSearch, BranchAndBoundIsEnumerationOnRandomWeightedGraphsWithTiesAndRepeatedLambda2) {
  std::mt19937 rng(4242);
  int instances = 0;
  double deviation = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Instance inst = RandomInstance(rng, trial);
    CutGraph g = GraphOf(inst, rng, trial % 3 == 0 ? 3 : 0);
    for (int budget = 1; budget <= 3; ++budget) {
      if (static_cast<int>(g.candidates.size()) < budget) continue;
      SCOPED_TRACE("trial " + std::to_string(trial) + " budget " + std::to_string(budget));
      const CutResult enumerated = ExactCut(g, budget, CutSearch::kEnumerate);
      // A random hint (any ψ candidates) and a nonsense one change nothing.
      CutGraph hinted = g;
      std::vector<int> pool = g.candidates;
      std::shuffle(pool.begin(), pool.end(), rng);
      hinted.hint.assign(pool.begin(), pool.begin() + budget);
      CutGraph bad = g;
      bad.hint = {-1, 1000};
      // Both ways of deciding the last two links: by each node's spectrum
      // (the default at this size) and by the root's resolvent.
      for (const int resolvent_from : {kResolventMinRobots, 0})
        for (const CutGraph* search : {&g, &hinted, &bad}) {
          ExpectEnumerationsCut(
              ExactCut(*search, budget, CutSearch::kBranchAndBound, {resolvent_from}), enumerated);
        }
      const double reference = ReferenceOptimum(g, budget);
      EXPECT_NEAR(enumerated.value, reference, 1e-9);
      deviation = std::max(deviation, std::abs(enumerated.value - reference));
      ++instances;
    }
  }
  EXPECT_GT(instances, 500);
  EXPECT_LT(deviation, 1e-9);
}


// Larger graphs, the last two links decided by the resolvent (docs/model.md
// §1a, bound 5; forced below kResolventMinRobots), where most pairs never
// reach an eigen-solve:
// random geometric graphs with continuous weights, weights from {1, 2}
// (ties), circulant graphs of unit weights (repeated λ₂, many equal cuts) and
// graphs with a robot of degree 1 or 2 (the optimum disconnects: every
// disconnecting cut ties at λ₂ ≈ 0). Still enumeration's cut, bit for bit.
Instance LargerInstance(std::mt19937& rng, int kind, int n) {
  Instance g{n, {}, {}};
  std::vector<double> w;
  auto add = [&](int i, int j, double x) {
    g.links.push_back({std::min(i, j), std::max(i, j), LinkKind::kInLayer, false});
    w.push_back(x);
  };
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<double, double>> at(n);
  for (auto& p : at) p = {u(rng), u(rng)};
  auto near = [&](int i, int j) { return std::hypot(at[i].first - at[j].first, at[i].second - at[j].second); };
  switch (kind % 4) {
    case 0:  // geometric, weight decaying with distance
    case 1:  // geometric, weights 1 or 2
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (j == i + 1 || near(i, j) < 0.45)
            add(i, j, kind % 4 == 0 ? std::exp(-2.0 * near(i, j)) : 1.0 + static_cast<double>(rng() % 2));
      break;
    case 2:  // circulant: i ~ i ± 1, i ± 2, i ± 3
      for (int i = 0; i < n; ++i)
        for (int d = 1; d <= 3; ++d) add(i, (i + d) % n, 1.0);
      break;
    default:  // geometric, with robot n − 1 hanging on one or two links
      for (int i = 0; i + 1 < n; ++i)
        for (int j = i + 1; j + 1 < n; ++j)
          if (j == i + 1 || near(i, j) < 0.45) add(i, j, std::exp(-2.0 * near(i, j)));
      add(0, n - 1, 0.7);
      if (rng() % 2 == 0) add(n / 2, n - 1, 0.9);
      break;
  }
  g.weights = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  return g;
}

TEST(CutSearch, ResolventPairTestIsEnumerationOnLargerGraphsWithTiesAndRepeatedLambda2) {
  std::mt19937 rng(2626);
  long solves = 0, subsets = 0;
  int compared = 0;
  for (int trial = 0; trial < 16; ++trial) {
    for (int budget = 2; budget <= 3; ++budget) {
      const int n = budget == 2 ? 12 + static_cast<int>(rng() % 7) : 9 + static_cast<int>(rng() % 3);
      const Instance inst = LargerInstance(rng, trial, n);
      CutGraph g = GraphOf(inst, rng, trial % 5 == 4 ? 4 : 0);
      if (static_cast<int>(g.candidates.size()) < budget) continue;
      SCOPED_TRACE("trial " + std::to_string(trial) + " budget " + std::to_string(budget));
      const CutResult enumerated = ExactCut(g, budget, CutSearch::kEnumerate);
      CutGraph hinted = g;
      std::vector<int> pool = g.candidates;
      std::shuffle(pool.begin(), pool.end(), rng);
      hinted.hint.assign(pool.begin(), pool.begin() + budget);
      for (const CutGraph* search : {&g, &hinted}) {
        const CutResult bb = ExactCut(*search, budget, CutSearch::kBranchAndBound, {0});
        ExpectEnumerationsCut(bb, enumerated);
        solves += bb.eigen_solves;
        subsets += bb.subsets;
      }
      EXPECT_NEAR(enumerated.value, ReferenceOptimum(g, budget), 1e-9);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 32);
  EXPECT_LT(solves * 10, subsets);  // the pair test decides almost every pair
}

// ψ = 1 by the intact graph's resolvent (bound 6, forced below
// kSingleLinkResolventMinRobots): enumeration's cut and value bit for bit on
// the small random graphs (ties, repeated λ₂), the larger ones (equal cuts,
// robots hanging on one or two links) and graphs with some negative weights
// (finite, so the test applies; no disconnection rule), with and without a
// hint. The test excludes most links without a solve of their own.
TEST(CutSearch, SingleLinkResolventIsEnumerationWithTiesRepeatedLambda2AndNegativeWeights) {
  std::mt19937 rng(5151);
  long solves = 0, subsets = 0;
  int compared = 0;
  const BranchAndBoundOptions forced{kResolventMinRobots, kDisconnectMinRobots, kSparseLambda2MinRobots, 0};
  for (int trial = 0; trial < 90; ++trial) {
    Instance inst = trial < 40 ? RandomInstance(rng, trial) : LargerInstance(rng, trial, 14 + trial % 23);
    if (trial % 5 == 1)  // a few negative weights, off the path i ~ i + 1
      for (size_t k = 0; k < inst.links.size(); ++k)
        if (inst.links[k].j != inst.links[k].i + 1 && rng() % 6 == 0) inst.weights(k) *= -0.1;
    CutGraph g = GraphOf(inst, rng, trial % 3 == 0 ? 3 : 0);
    if (g.candidates.empty()) continue;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const CutResult enumerated = ExactCut(g, 1, CutSearch::kEnumerate);
    CutGraph hinted = g;
    hinted.hint = {g.candidates[rng() % g.candidates.size()]};
    for (const CutGraph* search : {&g, &hinted}) {
      const CutResult bb = ExactCut(*search, 1, CutSearch::kBranchAndBound, forced);
      ExpectEnumerationsCut(bb, enumerated);
      solves += bb.eigen_solves;
      subsets += bb.subsets;
    }
    EXPECT_NEAR(enumerated.value, ReferenceOptimum(g, 1), 1e-9);
    ++compared;
  }
  EXPECT_GT(compared, 80);
  EXPECT_LT(solves * 3, subsets);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::mas
