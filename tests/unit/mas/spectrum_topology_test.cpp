// λ₂ closed forms, repeated eigenvalues, components and bridges (Eigen and
// Boost.Graph behind gig::mas::Laplacian / FiedlerSpectrum / AnalyseTopology),
// checked against closed forms and an own BFS.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "gig/mas/network.h"
#include "gig/mas/topology.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::EdgesOf;
using testing::LinksOf;
using testing::RefComponents;
using Edges = std::vector<std::pair<int, int>>;
constexpr double kPi = std::numbers::pi;

Edges Path(int n) {
  Edges e;
  for (int i = 0; i + 1 < n; ++i) e.emplace_back(i, i + 1);
  return e;
}
Edges Cycle(int n) {
  Edges e = Path(n);
  e.emplace_back(0, n - 1);
  return e;
}
Edges Star(int n) {
  Edges e;
  for (int i = 1; i < n; ++i) e.emplace_back(0, i);
  return e;
}
Edges Complete(int n) {
  Edges e;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) e.emplace_back(i, j);
  return e;
}

Eigen::MatrixXd UnitLaplacian(int n, const Edges& e) {
  return Laplacian(n, LinksOf(e), Eigen::VectorXd::Ones(static_cast<Eigen::Index>(e.size())));
}

TEST(AlgebraicConnectivity, MatchesClosedFormsOfPathCycleStarComplete) {
  for (int n = 3; n <= 12; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    EXPECT_NEAR(AlgebraicConnectivity(UnitLaplacian(n, Path(n))), 2 * (1 - std::cos(kPi / n)),
                1e-12);
    EXPECT_NEAR(AlgebraicConnectivity(UnitLaplacian(n, Cycle(n))),
                2 * (1 - std::cos(2 * kPi / n)), 1e-12);
    EXPECT_NEAR(AlgebraicConnectivity(UnitLaplacian(n, Star(n))), 1.0, 1e-12);
    EXPECT_NEAR(AlgebraicConnectivity(UnitLaplacian(n, Complete(n))), double(n), 1e-11);
    EXPECT_NEAR(FiedlerSpectrum(UnitLaplacian(n, Path(n))).lambda2, 2 * (1 - std::cos(kPi / n)),
                1e-12);
  }
}

TEST(AlgebraicConnectivity, ScalesLinearlyWithUniformWeight) {
  const int n = 7;
  const auto links = LinksOf(Cycle(n));
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(n, 0.37);
  EXPECT_NEAR(AlgebraicConnectivity(Laplacian(n, links, w)), 0.37 * 2 * (1 - std::cos(2 * kPi / n)),
              1e-12);
}

TEST(FiedlerSpectrum, RepeatedLambda2HasRightValueAndMultiplicity) {
  struct Case {
    const char* name;
    int n;
    Edges e;
    double lambda2;
    int multiplicity;
  };
  const std::vector<Case> cases = {
      {"K4", 4, Complete(4), 4.0, 3},
      {"K6", 6, Complete(6), 6.0, 5},
      {"C5", 5, Cycle(5), 2 * (1 - std::cos(2 * kPi / 5)), 2},
      {"C8", 8, Cycle(8), 2 * (1 - std::cos(2 * kPi / 8)), 2},
      {"S5", 5, Star(5), 1.0, 3},  // star: eigenvalues 0, 1 (n−2 times), n
      {"P6", 6, Path(6), 2 * (1 - std::cos(kPi / 6)), 1},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Eigen::MatrixXd l = UnitLaplacian(c.n, c.e);
    const Spectrum s = FiedlerSpectrum(l);
    EXPECT_NEAR(s.lambda2, c.lambda2, 1e-11);
    EXPECT_EQ(s.multiplicity, c.multiplicity);
    ASSERT_EQ(s.fiedler.size(), c.n);
    EXPECT_NEAR(s.fiedler.norm(), 1.0, 1e-12);
    EXPECT_NEAR(s.fiedler.sum(), 0.0, 1e-10);  // orthogonal to 1
    EXPECT_LT((l * s.fiedler - c.lambda2 * s.fiedler).norm(), 1e-10);
  }
}

TEST(AlgebraicConnectivity, IsZeroForDisconnectedGraphAndTopologyCountsComponents) {
  // Two disjoint triangles, 0-1-2 and 3-4-5.
  const Edges e = {{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}};
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(6);
  EXPECT_NEAR(AlgebraicConnectivity(Laplacian(6, LinksOf(e), w)), 0.0, 1e-12);
  const Topology t = AnalyseTopology(6, LinksOf(e), w);
  EXPECT_EQ(t.num_components, 2);
  EXPECT_FALSE(t.connected());
  EXPECT_EQ(t.component[0], t.component[2]);
  EXPECT_EQ(t.component[3], t.component[5]);
  EXPECT_NE(t.component[0], t.component[3]);
  EXPECT_TRUE(t.bridges.empty());

  // Joining them makes it connected with exactly that one bridge; a cut link
  // (removed) or a zero-weight link disconnects it again.
  Edges joined = e;
  joined.emplace_back(2, 3);
  Eigen::VectorXd w7 = Eigen::VectorXd::Ones(7);
  EXPECT_GT(AlgebraicConnectivity(Laplacian(6, LinksOf(joined), w7)), 1e-3);
  const Topology tj = AnalyseTopology(6, LinksOf(joined), w7);
  EXPECT_TRUE(tj.connected());
  EXPECT_EQ(tj.bridges, std::vector<int>{6});
  std::vector<bool> removed(7, false);
  removed[6] = true;
  EXPECT_EQ(AnalyseTopology(6, LinksOf(joined), w7, removed).num_components, 2);
  EXPECT_NEAR(AlgebraicConnectivity(Laplacian(6, LinksOf(joined), w7, removed)), 0.0, 1e-12);
  w7(6) = 0.0;
  EXPECT_EQ(AnalyseTopology(6, LinksOf(joined), w7).num_components, 2);
}

// Bridges by definition: links whose removal increases the number of components.
std::vector<int> BruteForceBridges(int n, const Edges& e) {
  const int base = RefComponents(n, e);
  std::vector<int> out;
  for (size_t k = 0; k < e.size(); ++k) {
    Edges without = e;
    without.erase(without.begin() + static_cast<long>(k));
    if (RefComponents(n, without) > base) out.push_back(static_cast<int>(k));
  }
  return out;
}

TEST(AnalyseTopology, BridgesOfPathAreAllLinksAndCycleHasNone) {
  for (int n = 2; n <= 9; ++n) {
    const Edges p = Path(n);
    std::vector<int> all(p.size());
    for (size_t k = 0; k < p.size(); ++k) all[k] = static_cast<int>(k);
    EXPECT_EQ(AnalyseTopology(n, LinksOf(p), Eigen::VectorXd::Ones(p.size())).bridges, all);
    if (n >= 3) {
      const Edges c = Cycle(n);
      EXPECT_TRUE(AnalyseTopology(n, LinksOf(c), Eigen::VectorXd::Ones(c.size())).bridges.empty());
    }
  }
}

TEST(AnalyseTopology, Case1BridgesMatchBruteForce) {
  const auto model = testing::MakeCase1Model();
  const int n = model->num_robots();
  const Edges e = EdgesOf(model->links());
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(e.size());
  const Topology t = AnalyseTopology(n, model->links(), w);
  EXPECT_TRUE(t.connected());
  EXPECT_EQ(t.bridges, BruteForceBridges(n, e));

  // Only the UGV layer's links (others given weight 0): two triangles joined
  // by the protected link ugv3–ugv4, which is then the only bridge; the two
  // UAVs are isolated (3 components in all).
  Eigen::VectorXd wg = Eigen::VectorXd::Zero(e.size());
  Edges ugv_only;
  std::vector<int> ugv_index;  // position in ugv_only → model link index
  for (size_t k = 0; k < e.size(); ++k) {
    const Link& l = model->links()[k];
    if (l.kind == LinkKind::kInLayer && l.i >= 2) {
      wg(k) = 1.0;
      ugv_only.push_back(e[k]);
      ugv_index.push_back(static_cast<int>(k));
    }
  }
  const Topology tg = AnalyseTopology(n, model->links(), wg);
  EXPECT_EQ(tg.num_components, RefComponents(n, ugv_only));
  std::vector<int> expected;
  for (int k : BruteForceBridges(n, ugv_only)) expected.push_back(ugv_index[k]);
  EXPECT_EQ(tg.bridges, expected);
  ASSERT_EQ(expected.size(), 1u);
  EXPECT_TRUE(model->links()[expected[0]].is_protected);
}

TEST(AnalyseTopology, BridgesAndComponentsMatchBruteForceOnRandomSparseGraphs) {
  std::mt19937 rng(20240611);
  int total_bridges = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 9);
    std::bernoulli_distribution has(1.6 / n);
    Edges e;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (has(rng)) e.emplace_back(i, j);
    const Topology t = AnalyseTopology(n, LinksOf(e), Eigen::VectorXd::Ones(e.size()));
    EXPECT_EQ(t.num_components, RefComponents(n, e)) << "trial " << trial;
    EXPECT_EQ(t.bridges, BruteForceBridges(n, e)) << "trial " << trial;
    // Components agree with λ₂: connected ⇔ λ₂ > 0.
    const double l2 = AlgebraicConnectivity(UnitLaplacian(n, e));
    if (t.num_components == 1)
      EXPECT_GT(l2, 1e-9);
    else
      EXPECT_NEAR(l2, 0.0, 1e-12);
    total_bridges += static_cast<int>(t.bridges.size());
  }
  EXPECT_GT(total_bridges, 20);  // the sample exercises bridges at all
}

// λ₂ monotonicity: adding a link or raising a weight never decreases λ₂.
TEST(AlgebraicConnectivity, NeverDecreasesWhenALinkIsAddedOrAWeightRaised) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> wdist(0.01, 2.0), up(0.0, 1.5);
  int strict_increases = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 8);
    std::bernoulli_distribution has(0.45);
    Edges present, absent;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) (has(rng) ? present : absent).emplace_back(i, j);
    if (present.empty()) continue;
    Eigen::VectorXd w(present.size());
    for (auto& v : w) v = wdist(rng);
    const double before = AlgebraicConnectivity(Laplacian(n, LinksOf(present), w));
    // Raise one weight.
    Eigen::VectorXd w2 = w;
    w2(rng() % w2.size()) += up(rng);
    const double raised = AlgebraicConnectivity(Laplacian(n, LinksOf(present), w2));
    EXPECT_GE(raised, before - 1e-12) << "trial " << trial;
    // Add one link.
    if (!absent.empty()) {
      Edges more = present;
      more.push_back(absent[rng() % absent.size()]);
      Eigen::VectorXd w3(more.size());
      w3.head(w.size()) = w;
      w3(w.size()) = wdist(rng);
      const double added = AlgebraicConnectivity(Laplacian(n, LinksOf(more), w3));
      EXPECT_GE(added, before - 1e-12) << "trial " << trial;
      if (added > before + 1e-9) ++strict_increases;
    }
  }
  EXPECT_GT(strict_increases, 20);
}

}  // namespace
}  // namespace gig::mas
