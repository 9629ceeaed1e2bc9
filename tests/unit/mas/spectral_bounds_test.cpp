// The spectral bounds the exact attacker prunes with, against direct dense
// eigen-solves of the cut Laplacians (docs/model.md §1a): the spectrum on 1⊥,
// the rank-one downdate (secular equation), the multi-link bound from the
// concavity of λ_min and the Rayleigh upper bound.
#include "spectral_bounds.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::RefLaplacian;

// Least eigenvalue of m on 1⊥: shift the 1 direction far up, take the least.
double RefMinOnOnesComplement(const Eigen::MatrixXd& m) {
  const int n = static_cast<int>(m.rows());
  const Eigen::MatrixXd shifted = m + (1e3 / n) * Eigen::MatrixXd::Ones(n, n);
  return testing::MinEigenvalue(shifted);
}

struct Graph {
  int n;
  std::vector<std::pair<int, int>> edges;
  std::vector<double> w;
};

Graph RandomGraph(std::mt19937& rng, int n, double p) {
  std::bernoulli_distribution has(p);
  std::uniform_real_distribution<double> weight(0.05, 2.0);
  Graph g{n, {}, {}};
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (j == i + 1 || has(rng)) {
        g.edges.emplace_back(i, j);
        g.w.push_back(weight(rng));
      }
  return g;
}

// w bbᵀ for the edge (a, b).
Eigen::MatrixXd EdgeLaplacian(int n, int a, int b, double w) {
  return RefLaplacian(n, {{a, b}}, {w});
}

TEST(SpectralBounds, SpectrumOnOnesComplementIsTheLaplaciansWithoutTheOnesDirection) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    Graph g = RandomGraph(rng, 4 + trial, 0.4);
    if (trial % 3 == 0)
      g.edges.erase(g.edges.begin() + 1), g.w.erase(g.w.begin() + 1);  // maybe disconnected
    const Eigen::MatrixXd l = RefLaplacian(g.n, g.edges, g.w);
    const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(l, Eigen::EigenvaluesOnly);
    ASSERT_EQ(s.values.size(), g.n - 1);
    for (int i = 0; i < g.n - 1; ++i) EXPECT_NEAR(s.values(i), eig.eigenvalues()(i + 1), 1e-10);
    for (int i = 0; i < g.n - 1; ++i) {
      const Eigen::VectorXd q = s.vectors.col(i);
      EXPECT_NEAR(q.norm(), 1.0, 1e-12);
      EXPECT_NEAR(q.sum(), 0.0, 1e-12);
      EXPECT_LT((l * q - s.values(i) * q).norm(), 1e-10);
    }
  }
}

// Heap memory that held NaNs, freed and handed out again for the spectrum's
// working matrix (glibc reuses a freed block of the same size first): the
// spectrum must not depend on what the heap held before. Before the
// lower-triangle rule, garbage in the unread upper triangle made it NaN.
TEST(SpectralBounds, SpectrumDoesNotDependOnWhatTheHeapHeld) {
  std::mt19937 rng(23);
  for (int n : {5, 8, 13, 30}) {
    const Graph g = RandomGraph(rng, n, 0.5);
    const Eigen::MatrixXd l = RefLaplacian(g.n, g.edges, g.w);
    const ProjectedSpectrum clean = SpectrumOnOnesComplement(l);
    ASSERT_TRUE(clean.values.allFinite());
    for (int round = 0; round < 3; ++round) {
      {
        Eigen::MatrixXd poison = Eigen::MatrixXd::Constant(
            n - 1, n - 1, std::numeric_limits<double>::quiet_NaN());
        volatile double keep = poison(0, 0);  // the fill is not optimised away
        (void)keep;
      }
      const ProjectedSpectrum again = SpectrumOnOnesComplement(l);
      ASSERT_TRUE(again.values.allFinite()) << "n " << n;
      EXPECT_EQ(again.values, clean.values) << "n " << n;
      EXPECT_EQ(again.vectors, clean.vectors) << "n " << n;
    }
  }
}

TEST(SpectralBounds, DowndateIsALowerBoundWithinItsResolutionAndTheThresholdTestAgrees) {
  std::mt19937 rng(17);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Graph g = RandomGraph(rng, 5 + trial % 6, 0.5);
    const Eigen::MatrixXd l = RefLaplacian(g.n, g.edges, g.w);
    const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
    for (size_t e = 0; e < g.edges.size(); ++e) {
      const auto [a, b] = g.edges[e];
      for (double factor : {1.0, 2.0, 3.0}) {  // σ = r w, as the multi-link bound uses
        const double sigma = factor * g.w[e];
        const double exact = RefMinOnOnesComplement(l - EdgeLaplacian(g.n, a, b, sigma));
        const double lb = DowndatedMinEigenvalue(s, a, b, sigma, 1e-10);
        EXPECT_LE(lb, exact + 1e-11);
        EXPECT_GE(lb, exact - 1e-9);
        EXPECT_TRUE(DowndatedMinEigenvalueAbove(s, a, b, sigma, exact - 1e-7));
        EXPECT_FALSE(DowndatedMinEigenvalueAbove(s, a, b, sigma, exact + 1e-7));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

// Graphs whose spectra have repeated eigenvalues (unit-weight cycles and
// complete graphs, equal-weight stars) or a zero λ₂ (two components), where
// secular weights vanish and roots sit on poles: the downdate stays a lower
// bound within its resolution for every link and every σ = r w.
TEST(SpectralBounds, DowndateIsALowerBoundWithRepeatedEigenvaluesAndDisconnectedGraphs) {
  int checked = 0;
  double worst_above = -1.0, worst_below = 0.0;
  for (int n = 4; n <= 9; ++n) {
    std::vector<Graph> graphs(4, Graph{n, {}, {}});
    for (int i = 0; i < n; ++i) {
      graphs[0].edges.emplace_back(std::min(i, (i + 1) % n), std::max(i, (i + 1) % n));
      for (int j = i + 1; j < n; ++j) graphs[1].edges.emplace_back(i, j);
      if (i > 0) graphs[2].edges.emplace_back(0, i);
      for (int j = i + 1; j < n; ++j)
        if ((i < n / 2) == (j < n / 2)) graphs[3].edges.emplace_back(i, j);
    }
    for (Graph& g : graphs) {
      g.w.assign(g.edges.size(), 1.3);
      const Eigen::MatrixXd l = RefLaplacian(g.n, g.edges, g.w);
      const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
      for (size_t e = 0; e < g.edges.size(); ++e) {
        const auto [a, b] = g.edges[e];
        for (double factor : {1.0, 2.0, 3.0}) {
          const double sigma = factor * g.w[e];
          const double exact = RefMinOnOnesComplement(l - EdgeLaplacian(g.n, a, b, sigma));
          const double lb = DowndatedMinEigenvalue(s, a, b, sigma, 1e-10);
          EXPECT_LE(lb, exact + 1e-11);
          EXPECT_GE(lb, exact - 1e-9);
          worst_above = std::max(worst_above, lb - exact);
          worst_below = std::min(worst_below, lb - exact);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_LE(worst_above, 1e-11);
  EXPECT_GE(worst_below, -1e-9);
}

// The trace bound: whenever Σ_{f∈Q} φ_f(θ) < 1 (σ = w_f) the cut value is
// above θ; checked at thresholds just below the cut value (where it must
// fire for the bound to prune anything) and at random ones.
TEST(SpectralBounds, TraceBoundNeverClaimsAValueAboveTheCutValue) {
  std::mt19937 rng(2027);
  int claimed = 0, checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Graph g = RandomGraph(rng, 6 + trial % 6, 0.5);
    const Eigen::MatrixXd l = RefLaplacian(g.n, g.edges, g.w);
    const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
    const int m = static_cast<int>(g.edges.size());
    for (int r = 1; r <= 3 && r <= m; ++r) {
      for (int draw = 0; draw < 8; ++draw) {
        std::vector<int> q;
        while (static_cast<int>(q.size()) < r) {
          const int e = static_cast<int>(rng() % m);
          if (std::find(q.begin(), q.end(), e) == q.end()) q.push_back(e);
        }
        Eigen::MatrixXd cut = l;
        for (int e : q) cut -= EdgeLaplacian(g.n, g.edges[e].first, g.edges[e].second, g.w[e]);
        const double exact = RefMinOnOnesComplement(cut);
        std::uniform_real_distribution<double> below(exact - 1.0, s.lambda2());
        for (double theta : {exact - 1e-7, exact - 1e-3, exact - 0.1, below(rng), exact + 1e-7}) {
          if (!(theta < s.lambda2())) continue;
          double trace = 0.0;
          Eigen::VectorXd c2;
          for (int e : q) {
            SecularWeights(s, g.edges[e].first, g.edges[e].second, c2);
            trace += SecularFunction(s.values, c2, g.w[e], theta);
          }
          ++checked;
          if (trace < 1.0) {
            ++claimed;
            EXPECT_GT(exact, theta) << "trial " << trial << " r " << r;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(claimed, 100);  // the bound is not vacuous
}

TEST(SpectralBounds, ConcavityBoundIsBelowAndRayleighBoundAboveTheCutValue) {
  std::mt19937 rng(99);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Graph g = RandomGraph(rng, 6 + trial % 5, 0.6);
    const Eigen::MatrixXd l = RefLaplacian(g.n, g.edges, g.w);
    const ProjectedSpectrum s = SpectrumOnOnesComplement(l);
    const int m = static_cast<int>(g.edges.size());
    for (int r = 2; r <= 3 && r <= m; ++r) {
      for (int draw = 0; draw < 10; ++draw) {
        std::vector<int> q;
        while (static_cast<int>(q.size()) < r) {
          const int e = static_cast<int>(rng() % m);
          if (std::find(q.begin(), q.end(), e) == q.end()) q.push_back(e);
        }
        Eigen::MatrixXd cut = l;
        double jensen = 0.0, rayleigh = s.lambda2();
        for (int e : q) {
          const auto [a, b] = g.edges[e];
          cut -= EdgeLaplacian(g.n, a, b, g.w[e]);
          jensen += DowndatedMinEigenvalue(s, a, b, r * g.w[e], 1e-10) / r;
          rayleigh -= RayleighDrop(s, a, b, g.w[e]);
        }
        const double exact = RefMinOnOnesComplement(cut);
        EXPECT_LE(jensen, exact + 1e-11);
        EXPECT_GE(rayleigh, exact - 1e-11);
        // Weyl's bound λ₂ − Σ 2w is never tighter than the concavity bound.
        double weyl = s.lambda2();
        for (int e : q) weyl -= 2.0 * g.w[e];
        EXPECT_GE(jensen, weyl - 1e-9);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 400);
}

}  // namespace
}  // namespace gig::mas
