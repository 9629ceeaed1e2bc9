// The single-link resolvent (attackers/jamming/single_link_resolvent.h,
// docs/model.md §1a, bound 6) against the resolvent of the whole spectrum,
// and the lowest eigenpairs on 1⊥ against the whole spectrum; the search
// that uses it is compared with enumeration in cut_search_test.cpp.
#include "single_link_resolvent.h"

#include <gtest/gtest.h>

#include <random>

#include "spectral_bounds.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::RefLaplacian;

// A connected random graph: a path and other links with probability p;
// some weights negative when `negative` (still finite: not a graph
// Laplacian, as linearised weights can make it).
Eigen::MatrixXd RandomLaplacian(std::mt19937& rng, int n, double p, bool negative,
                                std::vector<std::pair<int, int>>* edges = nullptr) {
  std::bernoulli_distribution has(p), flip(0.1);
  std::uniform_real_distribution<double> weight(0.05, 2.0);
  std::vector<std::pair<int, int>> e;
  std::vector<double> w;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (j == i + 1 || has(rng)) {
        e.emplace_back(i, j);
        const double x = weight(rng);
        w.push_back(negative && j != i + 1 && flip(rng) ? -0.05 * x : x);
      }
  if (edges) *edges = e;
  return RefLaplacian(n, e, w);
}

TEST(SingleLinkResolvent, LowestEigenpairsAreTheSpectrumsFirst) {
  std::mt19937 rng(31);
  for (int n : {3, 6, 20, 45}) {
    const Eigen::MatrixXd l = RandomLaplacian(rng, n, 0.3, false);
    const ProjectedSpectrum all = SpectrumOnOnesComplement(l);
    for (int count : {1, 3}) {
      const ProjectedSpectrum low = LowestOnOnesComplement(l, count);
      const int k = std::min(count, n - 1);
      ASSERT_EQ(low.values.size(), k);
      ASSERT_EQ(low.vectors.cols(), k);
      for (int i = 0; i < k; ++i) {
        EXPECT_NEAR(low.values(i), all.values(i), 1e-12 * (1.0 + all.values(n - 2)));
        const Eigen::VectorXd q = low.vectors.col(i);
        EXPECT_NEAR(q.norm(), 1.0, 1e-12);
        EXPECT_NEAR(q.sum(), 0.0, 1e-12);
        EXPECT_LT((l * q - low.values(i) * q).norm(), 1e-10);
        EXPECT_EQ(low.by_robot.row(i), q.transpose());
      }
    }
  }
}

// bᵀ(L − θ)⁺b = Σᵢ cᵢ²/(μᵢ − θ) over every eigenpair, for every pair of
// robots, thresholds from far below λ₂ to just below it, graph Laplacians
// and Laplacians with negative weights, 1 to 3 lifted pairs.
TEST(SingleLinkResolvent, QuadraticIsTheWholeSpectrumsSecularSum) {
  std::mt19937 rng(47);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 5 + trial * 3;
    const Eigen::MatrixXd l = RandomLaplacian(rng, n, 0.35, trial % 3 == 2);
    const ProjectedSpectrum all = SpectrumOnOnesComplement(l);
    const double mu1 = all.values(0);
    ASSERT_GT(mu1, 0.0);
    for (double below : {1.0, 1e-2, 1e-6}) {
      const double theta = mu1 - below * std::max(mu1, 1e-3);
      for (int lifted : {1, 3}) {
        const ProjectedSpectrum low = LowestOnOnesComplement(l, lifted);
        const auto r = SingleLinkResolvent::At(l, low, theta, 10.0);
        ASSERT_TRUE(r.has_value()) << "trial " << trial << " θ " << theta;
        for (int a = 0; a < n; ++a)
          for (int b = a + 1; b < n; ++b) {
            Eigen::VectorXd c2;
            SecularWeights(all, a, b, c2);
            const double truth = (c2.array() / (all.values.array() - theta)).sum();
            // The whole spectrum's own error: its eigenvalues are good to about
            // 1e-15·λ_max·n, and c₁²/(μ₁ − θ) moves by that over μ₁ − θ.
            const double spectrum_error = 1e-15 * n * all.values(n - 2) / (mu1 - theta);
            EXPECT_NEAR(r->Quadratic(a, b), truth, (1e-10 + spectrum_error) * truth)
                << "trial " << trial << " θ " << theta << " link " << a << "-" << b;
            EXPECT_EQ(r->Quadratic(a, b), r->Quadratic(b, a));
            ++compared;
          }
      }
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(SingleLinkResolvent, NothingAtOrAboveLambda2) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd l = RandomLaplacian(rng, 12, 0.4, false);
  const ProjectedSpectrum low = LowestOnOnesComplement(l, 3);
  const double mu1 = low.values(0);
  EXPECT_FALSE(SingleLinkResolvent::At(l, low, mu1 * 1.01, 5.0).has_value());
  EXPECT_FALSE(SingleLinkResolvent::At(l, low, low.values(1) + 0.1, 5.0).has_value());
  EXPECT_FALSE(SingleLinkResolvent::At(l, low, 0.5 * mu1, 0.0).has_value());  // γ must be > 0
  EXPECT_FALSE(SingleLinkResolvent::At(l, low, std::nan(""), 5.0).has_value());
  EXPECT_TRUE(SingleLinkResolvent::At(l, low, 0.5 * mu1, 5.0).has_value());
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::mas
