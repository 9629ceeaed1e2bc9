// The resolvent behind the exact attacker's last two links (cut_resolvent.h,
// docs/model.md §1a bound 5) against independent truth: Z_P against the
// inverse of L_P − θ + 11ᵀ formed directly (less its 11ᵀ part), and the pair
// test against a reference eigen-solve of the graph with the two links cut,
// on random graphs with continuous weights, weights from {1, 2} (ties), and
// cycles and complete graphs of unit weights (repeated λ₂).
#include "cut_resolvent.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "gig/mas/network.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

struct Graph {
  int n;
  std::vector<Link> links;
  Eigen::VectorXd weights;
};

Graph RandomConnectedGraph(std::mt19937& rng, int kind) {
  const int n = 6 + static_cast<int>(rng() % 7);
  Graph g{n, {}, {}};
  std::vector<double> w;
  auto add = [&](int i, int j, double x) {
    g.links.push_back({std::min(i, j), std::max(i, j), LinkKind::kInLayer, false});
    w.push_back(x);
  };
  std::uniform_real_distribution<double> u(0.05, 2.0);
  std::bernoulli_distribution coin(0.5);
  switch (kind % 3) {
    case 0:
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (j == i + 1 || coin(rng)) add(i, j, u(rng));
      break;
    case 1:
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (j == i + 1 || coin(rng)) add(i, j, 1.0 + static_cast<double>(rng() % 2));
      break;
    default:
      if (coin(rng)) {
        for (int i = 0; i < n; ++i) add(i, (i + 1) % n, 1.0);
      } else {
        for (int i = 0; i < n; ++i)
          for (int j = i + 1; j < n; ++j) add(i, j, 1.0);
      }
      break;
  }
  g.weights = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  return g;
}

// The Laplacian without the links in `cut`, from the definition.
Eigen::MatrixXd ReferenceLaplacian(const Graph& g, const std::vector<int>& cut) {
  std::vector<std::pair<int, int>> edges;
  std::vector<double> w;
  for (size_t k = 0; k < g.links.size(); ++k) {
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    edges.emplace_back(g.links[k].i, g.links[k].j);
    w.push_back(g.weights(static_cast<Eigen::Index>(k)));
  }
  return testing::RefLaplacian(g.n, edges, w);
}

// (L − θ)⁻¹ on 1⊥, from a direct inverse: L − θ + 11ᵀ is L − θ on 1⊥ and
// n − θ along 1.
Eigen::MatrixXd ReferenceResolvent(const Eigen::MatrixXd& l, double theta) {
  const auto n = static_cast<double>(l.rows());
  const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(l.rows(), l.rows());
  const Eigen::MatrixXd shifted = l - theta * Eigen::MatrixXd::Identity(l.rows(), l.rows()) + ones;
  return shifted.inverse() - ones / (n * (n - theta));
}

std::vector<int> DistinctLinks(std::mt19937& rng, int links, int count) {
  std::vector<int> all(links);
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(count);
  return all;
}

TEST(CutResolvent, IsTheInverseOfTheCutLaplacianOnTheOnesComplement) {
  std::mt19937 rng(2601);
  int compared = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Graph g = RandomConnectedGraph(rng, trial);
    const Eigen::MatrixXd l = Laplacian(g.n, g.links, g.weights);
    const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
    const double theta = s.lambda2() * std::uniform_real_distribution<double>(-0.5, 0.9)(rng);
    const Resolvent z = ResolventAt(s, theta);
    EXPECT_LT((z.z - ReferenceResolvent(l, theta)).cwiseAbs().maxCoeff(), 1e-9);
    const int k = std::min<int>(static_cast<int>(rng() % 3), static_cast<int>(g.links.size()));
    const std::vector<int> cut = DistinctLinks(rng, static_cast<int>(g.links.size()), k);
    const Eigen::MatrixXd lp = ReferenceLaplacian(g, cut);
    const double lambda2_cut = testing::RefLambda2(lp);
    const CutResolvent zp(z, g.links, g.weights, cut);
    if (std::abs(lambda2_cut - theta) < 1e-6) continue;  // valid() decides near the boundary
    EXPECT_EQ(zp.valid(), lambda2_cut > theta + 1e-5) << "trial " << trial;
    if (!zp.valid()) continue;
    const Eigen::MatrixXd ref = ReferenceResolvent(lp, theta);
    Eigen::VectorXd column;
    for (int a = 0; a < g.n; ++a)
      for (int b = 0; b < g.n; ++b) {
        if (a == b) continue;
        zp.Column(a, b, column);
        const Eigen::VectorXd expected = ref.col(a) - ref.col(b);
        const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
        EXPECT_LT((column - expected).cwiseAbs().maxCoeff(), 1e-8 * scale);
        EXPECT_NEAR(zp.Quadratic(a, b), expected(a) - expected(b), 1e-8 * scale);
      }
    ++compared;
  }
  EXPECT_GT(compared, 60);
}

TEST(CutResolvent, PairTestIsWhetherLambda2StaysAboveTheThreshold) {
  std::mt19937 rng(2602);
  int above = 0, below = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Graph g = RandomConnectedGraph(rng, trial);
    const int m = static_cast<int>(g.links.size());
    if (m < 3) continue;
    const Eigen::MatrixXd l = Laplacian(g.n, g.links, g.weights);
    const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
    const double theta = s.lambda2() * std::uniform_real_distribution<double>(0.0, 0.95)(rng);
    const Resolvent z = ResolventAt(s, theta);
    const int k = static_cast<int>(rng() % std::min(3, m - 1));
    const std::vector<int> picked = DistinctLinks(rng, m, k + 2);
    const std::vector<int> cut(picked.begin(), picked.begin() + k);
    const CutResolvent zp(z, g.links, g.weights, cut);
    if (!zp.valid()) continue;
    const int f = picked[k], h = picked[k + 1];
    const Link& lf = g.links[f];
    const Link& lh = g.links[h];
    const double pf = g.weights(f) * zp.Quadratic(lf.i, lf.j);
    const double ph = g.weights(h) * zp.Quadratic(lh.i, lh.j);
    Eigen::VectorXd column;
    zp.Column(lf.i, lf.j, column);
    const double cross = std::sqrt(g.weights(f) * g.weights(h)) * (column(lh.i) - column(lh.j));
    const double truth = testing::RefLambda2(ReferenceLaplacian(g, picked));
    if (std::abs(truth - theta) < 1e-7) continue;
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(PairStaysAbove(pf, ph, cross), truth > theta);
    // λ_max ≤ trace: the trace test never excludes what the exact test keeps.
    if (pf + ph < 1.0) EXPECT_GT(truth, theta);
    EXPECT_EQ(PairLargestEigenvalue(pf, ph, cross) < 1.0, truth > theta);
    (truth > theta ? above : below) += 1;
  }
  EXPECT_GT(above, 50);
  EXPECT_GT(below, 50);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::mas
