// Lanczos (sparse_spectrum.h) against the dense solver and against closed
// forms: λ₂ to 1e-9 and the same Fiedler space (compared as projectors, since
// a repeated λ₂ has no preferred vector), on random sparse graphs, graphs
// with repeated λ₂ (cycles, hypercubes, complete graphs) and disconnected
// graphs (λ₂ = 0). Also the dense dsyevd wrapper against Eigen's solver.
#include "gig/mas/sparse_spectrum.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "gig/mas/symmetric_eigen.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

struct Net {
  int n;
  std::vector<Link> links;
  Eigen::VectorXd w;
};

Net Make(int n, const std::vector<std::pair<int, int>>& edges, const std::vector<double>& w) {
  Net g{n, testing::LinksOf(edges), Eigen::VectorXd(static_cast<Eigen::Index>(w.size()))};
  for (size_t k = 0; k < w.size(); ++k) g.w(static_cast<Eigen::Index>(k)) = w[k];
  return g;
}

// The orthogonal projector onto span(1/√n, space): the Fiedler space with the
// constant direction added, so that a disconnected graph's 0-eigenspace (of
// which the dense solver returns any basis) compares too.
Eigen::MatrixXd ProjectorWithOnes(const Eigen::MatrixXd& space) {
  const auto n = space.rows();
  Eigen::MatrixXd basis(n, space.cols() + 1);
  basis.col(0) = Eigen::VectorXd::Constant(n, 1.0 / std::sqrt(double(n)));
  basis.rightCols(space.cols()) = space;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, basis.cols());
  return q * q.transpose();
}

void ExpectSameSpectrum(const Net& g, const std::string& what, double expected = -1.0) {
  SCOPED_TRACE(what);
  const Spectrum dense = FiedlerSpectrum(Laplacian(g.n, g.links, g.w));
  const Spectrum lanczos = LanczosFiedlerSpectrum(g.n, g.links, g.w);
  EXPECT_NEAR(lanczos.lambda2, dense.lambda2, 1e-9);
  if (expected >= 0.0) EXPECT_NEAR(lanczos.lambda2, expected, 1e-9);
  EXPECT_NEAR(lanczos.fiedler.norm(), 1.0, 1e-12);
  EXPECT_NEAR(lanczos.fiedler.sum(), 0.0, 1e-9);
  const Eigen::MatrixXd l = Laplacian(g.n, g.links, g.w);
  EXPECT_LT((l * lanczos.fiedler - lanczos.lambda2 * lanczos.fiedler).norm(), 1e-8);
  ASSERT_EQ(lanczos.multiplicity, dense.multiplicity);
  // A disconnected graph's 0-eigenspace includes 1, and the dense solver
  // returns any basis of it: compared with the components by the caller.
  if (dense.lambda2 > 1e-9)
    EXPECT_LT((ProjectorWithOnes(lanczos.fiedler_space) - ProjectorWithOnes(dense.fiedler_space))
                  .norm(),
              1e-7);
}

TEST(LanczosFiedlerSpectrum, AgreesWithTheDenseSolverOnRandomSparseGraphs) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> weight(0.05, 2.0);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 16 + static_cast<int>(rng() % 60);
    std::vector<std::pair<int, int>> e;
    std::vector<double> w;
    for (int i = 0; i + 1 < n; ++i) e.emplace_back(i, i + 1);  // a path: connected
    for (int extra = 0; extra < 2 * n; ++extra) {
      const int a = static_cast<int>(rng() % n), b = static_cast<int>(rng() % n);
      if (a != b) e.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    for (size_t k = 0; k < e.size(); ++k) w.push_back(weight(rng));
    ExpectSameSpectrum(Make(n, e, w), "random " + std::to_string(trial));
  }
}

TEST(LanczosFiedlerSpectrum, RepeatedLambda2GivesTheWholeFiedlerSpace) {
  constexpr double kPi = 3.14159265358979323846;
  for (int n : {16, 25, 40}) {  // the cycle: λ₂ = 2(1 − cos 2π/n), twice
    std::vector<std::pair<int, int>> e;
    for (int i = 0; i < n; ++i) e.emplace_back(std::min(i, (i + 1) % n), std::max(i, (i + 1) % n));
    const Net g = Make(n, e, std::vector<double>(e.size(), 0.7));
    ExpectSameSpectrum(g, "cycle " + std::to_string(n), 0.7 * 2 * (1 - std::cos(2 * kPi / n)));
    EXPECT_EQ(LanczosFiedlerSpectrum(g.n, g.links, g.w).multiplicity, 2);
  }
  for (int d : {4, 5, 6}) {  // the hypercube: λ₂ = 2, d times
    const int n = 1 << d;
    std::vector<std::pair<int, int>> e;
    for (int i = 0; i < n; ++i)
      for (int b = 0; b < d; ++b)
        if (i < (i ^ (1 << b))) e.emplace_back(i, i ^ (1 << b));
    const Net g = Make(n, e, std::vector<double>(e.size(), 1.0));
    ExpectSameSpectrum(g, "hypercube " + std::to_string(d), 2.0);
    EXPECT_EQ(LanczosFiedlerSpectrum(g.n, g.links, g.w).multiplicity, d);
  }
  {  // the complete graph K₁₈: λ₂ = 18, n − 1 times
    std::vector<std::pair<int, int>> e;
    for (int i = 0; i < 18; ++i)
      for (int j = i + 1; j < 18; ++j) e.emplace_back(i, j);
    const Net g = Make(18, e, std::vector<double>(e.size(), 1.0));
    ExpectSameSpectrum(g, "complete 18", 18.0);
    EXPECT_EQ(LanczosFiedlerSpectrum(g.n, g.links, g.w).multiplicity, 17);
  }
}

TEST(LanczosFiedlerSpectrum, DisconnectedGraphsHaveLambda2Zero) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> weight(0.1, 1.5);
  for (int parts : {2, 3, 5}) {
    const int size = 8;
    const int n = parts * size;
    std::vector<std::pair<int, int>> e;
    std::vector<double> w;
    for (int p = 0; p < parts; ++p)
      for (int i = 0; i + 1 < size; ++i) {
        e.emplace_back(p * size + i, p * size + i + 1);
        w.push_back(weight(rng));
        if (i + 3 < size) {
          e.emplace_back(p * size + i, p * size + i + 3);
          w.push_back(weight(rng));
        }
      }
    const Net g = Make(n, e, w);
    ExpectSameSpectrum(g, std::to_string(parts) + " parts", 0.0);
    const Spectrum s = LanczosFiedlerSpectrum(g.n, g.links, g.w);
    EXPECT_EQ(s.multiplicity, parts - 1);
    // With 1 added, the Fiedler space is that of the components' indicators.
    Eigen::MatrixXd components = Eigen::MatrixXd::Zero(n, n);
    for (int p = 0; p < parts; ++p)
      components.block(p * size, p * size, size, size).setConstant(1.0 / size);
    EXPECT_LT((ProjectorWithOnes(s.fiedler_space) - components).norm(), 1e-7);
  }
}

TEST(SymmetricEigen, MatchesEigensSolverAndIsNanOnNonFiniteInput) {
  std::mt19937 rng(3);
  std::normal_distribution<double> z;
  for (int n : {1, 2, 7, 40, 130}) {
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) a(i, j) = a(j, i) = z(rng);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ref(a);
    const Eigen::VectorXd values = SymmetricEigenvalues(a);
    EXPECT_LT((values - ref.eigenvalues()).norm(), 1e-11 * n);
    Eigen::MatrixXd v = a;
    Eigen::VectorXd pair_values;
    SymmetricEigenpairs(v, pair_values);
    EXPECT_LT((pair_values - ref.eigenvalues()).norm(), 1e-11 * n);
    EXPECT_LT((a * v - v * pair_values.asDiagonal()).norm(), 1e-10 * n);
    EXPECT_LT((v.transpose() * v - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-12 * n);
  }
  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(3, 3);
  bad(1, 0) = bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(SymmetricEigenvalues(bad).array().isNaN().all());
}

// Only the lower triangle is read: whatever the strict upper triangle holds
// (callers leave it uninitialised) changes neither the values nor the pairs.
TEST(SymmetricEigen, TheStrictUpperTriangleIsNeverRead) {
  std::mt19937 rng(11);
  std::normal_distribution<double> z;
  for (int n : {2, 6, 25}) {
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) a(i, j) = a(j, i) = z(rng);
    Eigen::MatrixXd garbage = a;
    for (int j = 1; j < n; ++j)
      for (int i = 0; i < j; ++i)
        garbage(i, j) = (i + j) % 2 ? std::numeric_limits<double>::quiet_NaN()
                                    : std::numeric_limits<double>::infinity();
    const Eigen::VectorXd values = SymmetricEigenvalues(a);
    EXPECT_EQ(SymmetricEigenvalues(garbage), values) << n;
    Eigen::MatrixXd v = a, w = garbage;
    Eigen::VectorXd pv, pw;
    SymmetricEigenpairs(v, pv);
    SymmetricEigenpairs(w, pw);
    EXPECT_EQ(pw, pv) << n;
    EXPECT_EQ(w, v) << n;
  }
  Eigen::MatrixXd lower_nan = Eigen::MatrixXd::Identity(3, 3);
  lower_nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(SymmetricEigenvalues(lower_nan).array().isNaN().all());
}

}  // namespace
}  // namespace gig::mas

namespace gig::mas {
namespace GIG_TEST_LOCAL {

// Lambda2 of a state takes Lanczos for a large sparse network; it must give
// the dense λ₂ (of the robots still there when some are lost).
TEST(Lambda2, LargeSparseNetworksGoToLanczosAndAgreeWithTheDenseSolver) {
  std::mt19937 rng(90);
  auto model = testing::MakeRandomModel(rng, 60, 70, 0.08, 6.0);
  const long links = static_cast<long>(model->links().size());
  ASSERT_TRUE(UseLanczos(model->num_robots(), links));
  MasState state(model->initial_positions());
  const Eigen::VectorXd w = LinkWeights(*model, model->initial_positions());
  EXPECT_NEAR(Lambda2(*model, state),
              AlgebraicConnectivity(Laplacian(model->num_robots(), model->links(), w)), 1e-9);
  state.failed() = {3, 77};
  std::vector<int> alive;
  for (int i = 0; i < model->num_robots(); ++i)
    if (!state.failed().count(i)) alive.push_back(i);
  const NetworkOf net = StateNetwork(*model, state);
  EXPECT_NEAR(Lambda2(*model, state),
              AlgebraicConnectivity(Laplacian(model->num_robots(), model->links(), net.weights),
                                    alive),
              1e-9);
}

}  // namespace
}  // namespace gig::mas
