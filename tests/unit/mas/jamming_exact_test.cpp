// The exact jammer (paper problem Q_Aᵏ) against an own brute force: own
// subset recursion, own Laplacian, own λ₂ with Eigen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "gig/mas/state.h"
#include "jamming_exact.h"
#include "test_models.h"

namespace gig::mas {
namespace {

using testing::RefLambda2;
using testing::RefLaplacian;

struct Brute {
  double value = std::numeric_limits<double>::infinity();
  long subsets = 0;
};

// λ₂ of the network without the links flagged in `cut`, computed independently.
double RefLambda2Without(const Model& m, const std::vector<double>& w, const std::vector<bool>& cut) {
  std::vector<std::pair<int, int>> edges;
  std::vector<double> ew;
  for (size_t l = 0; l < m.links().size(); ++l)
    if (!cut[l]) {
      edges.emplace_back(m.links()[l].i, m.links()[l].j);
      ew.push_back(w[l]);
    }
  return RefLambda2(RefLaplacian(m.num_robots(), edges, ew));
}

// Every k-subset of `items` by include/exclude recursion; λ₂ of what remains.
void Recurse(const Model& m, const std::vector<double>& w, const std::vector<int>& items,
             size_t next, int k, std::vector<bool>& cut, Brute& out) {
  if (k == 0) {
    out.value = std::min(out.value, RefLambda2Without(m, w, cut));
    ++out.subsets;
    return;
  }
  if (items.size() - next < static_cast<size_t>(k)) return;
  cut[items[next]] = true;
  Recurse(m, w, items, next + 1, k - 1, cut, out);
  cut[items[next]] = false;
  Recurse(m, w, items, next + 1, k, cut, out);
}

std::vector<double> RefWeights(const Model& m, const Eigen::MatrixXd& x, bool cutoff) {
  const testing::PaperWeight f;
  std::vector<double> w;
  for (const auto& l : m.links()) {
    const double d = (x.row(l.i) - x.row(l.j)).squaredNorm();
    w.push_back(cutoff && d > f.c2 ? 0.0 : f.Value(d));
  }
  return w;
}

std::vector<int> RefTargets(const Model& m, const std::vector<double>& w, TargetSet t) {
  std::vector<int> out;
  for (size_t l = 0; l < m.links().size(); ++l) {
    const Link& link = m.links()[l];
    if (link.is_protected || w[l] <= 0.0) continue;
    if (t == TargetSet::kCrossLayer && link.kind != LinkKind::kCrossLayer) continue;
    if (t == TargetSet::kInLayer && link.kind != LinkKind::kInLayer) continue;
    out.push_back(static_cast<int>(l));
  }
  return out;
}

// λ₂ after cutting `links`, computed independently.
double RefLambda2After(const Model& m, const std::vector<double>& w, const std::vector<int>& links) {
  std::vector<bool> cut(m.links().size(), false);
  for (int l : links) cut[l] = true;
  return RefLambda2Without(m, w, cut);
}

void CheckAgainstBruteForce(const std::shared_ptr<const Model>& model, bool cutoff,
                            const std::string& what, int& compared) {
  const Eigen::MatrixXd& x = model->initial_positions();
  const std::vector<double> w = RefWeights(*model, x, cutoff);
  const MasState state(x);
  for (TargetSet ts : {TargetSet::kAll, TargetSet::kCrossLayer, TargetSet::kInLayer}) {
    const std::vector<int> targets = RefTargets(*model, w, ts);
    for (int budget = 1; budget <= 3; ++budget) {
      SCOPED_TRACE(what + " targets " + std::to_string(int(ts)) + " budget " +
                   std::to_string(budget));
      if (static_cast<int>(targets.size()) < budget) continue;
      const ExactJammer jammer(model, budget, ts);
      EXPECT_EQ(jammer.Targets(x), targets);

      Brute brute;
      std::vector<bool> cut(model->links().size(), false);
      Recurse(*model, w, targets, 0, budget, cut, brute);
      ASSERT_EQ(brute.subsets, testing::Binomial(static_cast<int>(targets.size()), budget));

      const AttackResponse r = jammer.BestResponse(state);
      EXPECT_NEAR(r.value, brute.value, 1e-9 * std::max(1.0, std::abs(brute.value)));
      EXPECT_EQ(r.evaluations, brute.subsets);
      auto cut_action = std::dynamic_pointer_cast<const LinkCut>(r.action);
      ASSERT_TRUE(cut_action);
      const std::vector<int>& chosen = cut_action->links();
      EXPECT_EQ(static_cast<int>(chosen.size()), budget);
      EXPECT_EQ(std::set<int>(chosen.begin(), chosen.end()).size(), chosen.size());
      for (int l : chosen) {
        EXPECT_FALSE(model->links()[l].is_protected);
        EXPECT_TRUE(std::find(targets.begin(), targets.end(), l) != targets.end());
      }
      // The chosen cut really achieves the optimum (ties may pick another set).
      EXPECT_NEAR(RefLambda2After(*model, w, chosen), brute.value,
                  1e-9 * std::max(1.0, std::abs(brute.value)));
      // Actions() enumerates exactly the C(|targets|, ψ) candidate cuts.
      EXPECT_EQ(static_cast<long>(jammer.Actions(state).size()), brute.subsets);
      ++compared;
    }
  }
}

TEST(ExactJammer, ExactAttackerMatchesBruteForceOnRandomGraphs) {
  std::mt19937 rng(12345);
  int compared = 0;
  for (int g = 0; g < 24; ++g) {
    const int top = 1 + static_cast<int>(rng() % 3);
    const int bottom = 3 + static_cast<int>(rng() % 4);
    const bool cutoff = g % 3 == 0;  // some links then have weight 0
    auto model = testing::MakeRandomModel(rng, top, bottom, 0.45, cutoff ? 3.0 : 2.5, cutoff);
    CheckAgainstBruteForce(model, cutoff, "graph " + std::to_string(g), compared);
  }
  EXPECT_GT(compared, 24 * 6);
}

TEST(ExactJammer, Case1MatchesBruteForceAndNeverCutsTheProtectedLink) {
  auto model = testing::MakeCase1Model();
  int compared = 0;
  CheckAgainstBruteForce(model, false, "case 1", compared);
  EXPECT_EQ(compared, 9);
  const ExactJammer all(model, 1, TargetSet::kAll);
  const auto targets = all.Targets(model->initial_positions());
  EXPECT_EQ(targets.size(), model->links().size() - 1);
  const int prot = model->FindLink(4, 5);  // ugv.3 – ugv.4
  ASSERT_GE(prot, 0);
  EXPECT_TRUE(model->links()[prot].is_protected);
  EXPECT_TRUE(std::find(targets.begin(), targets.end(), prot) == targets.end());
  EXPECT_EQ(ExactJammer(model, 2, TargetSet::kCrossLayer).Targets(model->initial_positions()).size(),
            12u);
  EXPECT_EQ(ExactJammer(model, 2, TargetSet::kInLayer).Targets(model->initial_positions()).size(),
            7u);
}

// A protected bridge is never cut although cutting it would be the best
// attack: triangle 0-1-2 with pendant 3 hanging on the protected link 2-3
// (listed first, so a tie-break could not hide a wrong choice).
TEST(ExactJammer, ProtectedBridgeIsNeverCutEvenWhenItWouldDisconnect) {
  std::vector<Layer> layers = {Layer{"a", 0.0, 0.1, {0, 1, 2, 3}}};
  Eigen::MatrixXd x(4, 3);
  x << 0, 0, 0, 1, 0, 0, 0.5, 0.8, 0, 0.5, 1.9, 0;
  std::vector<Link> links = {{2, 3, LinkKind::kInLayer, true},
                             {0, 1, LinkKind::kInLayer, false},
                             {0, 2, LinkKind::kInLayer, false},
                             {1, 2, LinkKind::kInLayer, false}};
  auto model = std::make_shared<Model>(
      layers, std::vector<std::string>{"a.1", "a.2", "a.3", "a.4"}, x, links, 0.1,
      std::make_shared<ExponentialDecay>(0.1, 2, 6, false, false));
  const std::vector<double> w = RefWeights(*model, x, false);
  ASSERT_NEAR(RefLambda2After(*model, w, {0}), 0.0, 1e-12);  // the cut that would win
  double best = std::numeric_limits<double>::infinity();
  for (int l = 1; l <= 3; ++l) best = std::min(best, RefLambda2After(*model, w, {l}));
  ASSERT_GT(best, 1e-3);
  const ExactJammer j(model, 1, TargetSet::kAll);
  const AttackResponse r = j.BestResponse(MasState(x));
  auto cut = std::dynamic_pointer_cast<const LinkCut>(r.action);
  ASSERT_TRUE(cut);
  ASSERT_EQ(cut->links().size(), 1u);
  EXPECT_NE(cut->links()[0], 0);
  EXPECT_NEAR(r.value, best, 1e-12);
  EXPECT_EQ(r.evaluations, 3);
}

}  // namespace
}  // namespace gig::mas
