// The exact jammer (paper problem Q_Aᵏ), by branch and bound and by
// enumeration, against an own brute force: own subset recursion, own
// Laplacian, own λ₂ with Eigen, own tie rule (the lexicographically first
// subset among those within 1e-12 relative of the least λ₂).
#include "jamming_exact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "gig/mas/state.h"
#include "jamming_greedy.h"
#include "target_set.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::RefLambda2;
using testing::RefLaplacian;

struct Brute {
  double value = std::numeric_limits<double>::infinity();
  long subsets = 0;
  std::vector<std::pair<std::vector<int>, double>> all;  // every subset, lexicographic order
  // The tie rule: the first subset (in lexicographic order) within 1e-12
  // relative of the least value.
  std::vector<int> Winner() const {
    for (const auto& [subset, v] : all)
      if (v <= value + 1e-12 * std::max(1.0, std::abs(value))) return subset;
    return {};
  }
};

// λ₂ of the network without the links flagged in `cut`, computed independently.
double RefLambda2Without(const Model& m, const std::vector<double>& w,
                         const std::vector<bool>& cut) {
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
    const double v = RefLambda2Without(m, w, cut);
    out.value = std::min(out.value, v);
    std::vector<int> subset;
    for (int l : items)
      if (cut[l]) subset.push_back(l);
    out.all.emplace_back(subset, v);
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
double RefLambda2After(const Model& m, const std::vector<double>& w,
                       const std::vector<int>& links) {
  std::vector<bool> cut(m.links().size(), false);
  for (int l : links) cut[l] = true;
  return RefLambda2Without(m, w, cut);
}

// The exact attacker with `search` against the brute force: value, the tie
// winner, the cut's own λ₂, its eigen-solve count; and its search figures.
void CheckExact(const std::shared_ptr<const Model>& model, const MasState& state,
                const std::vector<double>& w, const TargetSpec& ts, int budget, CutSearch search,
                const Brute& brute) {
  SCOPED_TRACE(std::string("search ") + ToString(search));
  const ExactJammer jammer(model, budget, ts, search);
  const AttackResponse r = jammer.BestResponse(state);
  const double tol = 1e-9 * std::max(1.0, std::abs(brute.value));
  EXPECT_NEAR(r.value, brute.value, tol);
  auto cut_action = std::dynamic_pointer_cast<const LinkCut>(r.action);
  ASSERT_TRUE(cut_action);
  const std::vector<int>& chosen = cut_action->links();
  EXPECT_EQ(chosen, brute.Winner());
  EXPECT_EQ(std::set<int>(chosen.begin(), chosen.end()).size(), chosen.size());
  for (int l : chosen) EXPECT_FALSE(model->links()[l].is_protected);
  EXPECT_NEAR(RefLambda2After(*model, w, chosen), brute.value, tol);
  EXPECT_EQ(r.details["eigen_solves"].get<long>(), r.evaluations);
  EXPECT_EQ(r.details["subsets"].get<long>(), brute.subsets);
  if (search == CutSearch::kEnumerate) {
    EXPECT_EQ(r.evaluations, brute.subsets);
  } else {
    // Every subset is either evaluated or excluded by a bound, never both.
    EXPECT_EQ(r.details["subsets_evaluated"].get<long>() + r.details["subsets_pruned"].get<long>(),
              brute.subsets);
  }
}

void CheckAgainstBruteForce(const std::shared_ptr<const Model>& model, bool cutoff,
                            const std::string& what, int& compared,
                            const std::vector<TargetSpec>& extra_sets = {}) {
  const Eigen::MatrixXd& x = model->initial_positions();
  const std::vector<double> w = RefWeights(*model, x, cutoff);
  const MasState state(x);
  std::vector<TargetSpec> sets = {TargetSet::kAll, TargetSet::kCrossLayer, TargetSet::kInLayer};
  sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
  for (const TargetSpec& ts : sets) {
    std::vector<int> targets;
    if (ts.set == TargetSet::kList) {
      for (int l : ts.links)
        if (w[l] > 0.0 && !model->links()[l].is_protected) targets.push_back(l);
    } else {
      targets = RefTargets(*model, w, ts.set);
    }
    for (int budget = 1; budget <= 3; ++budget) {
      SCOPED_TRACE(what + " targets " + ts.Describe() + " budget " + std::to_string(budget));
      if (static_cast<int>(targets.size()) < budget) continue;
      EXPECT_EQ(ExactJammer(model, budget, ts).Targets(x), targets);

      Brute brute;
      std::vector<bool> cut(model->links().size(), false);
      Recurse(*model, w, targets, 0, budget, cut, brute);
      ASSERT_EQ(brute.subsets, testing::Binomial(static_cast<int>(targets.size()), budget));

      CheckExact(model, state, w, ts, budget, CutSearch::kBranchAndBound, brute);
      CheckExact(model, state, w, ts, budget, CutSearch::kEnumerate, brute);
      // Actions() enumerates exactly the C(|targets|, ψ) candidate cuts, in
      // lexicographic order, whatever the search.
      const auto actions = ExactJammer(model, budget, ts).Actions(state);
      ASSERT_EQ(static_cast<long>(actions.size()), brute.subsets);
      for (size_t a = 0; a < actions.size(); ++a)
        EXPECT_EQ(dynamic_cast<const LinkCut&>(*actions[a]).links(), brute.all[a].first);
      ++compared;
    }
  }
}

// A random explicit target list: each unprotected link with probability ½.
TargetSpec RandomList(const Model& m, std::mt19937& rng) {
  std::vector<int> links;
  for (size_t l = 0; l < m.links().size(); ++l)
    if (!m.links()[l].is_protected && rng() % 2 == 0) links.push_back(static_cast<int>(l));
  if (links.empty()) links.push_back(m.links()[0].is_protected ? 1 : 0);
  return TargetSpec::List(links);
}

TEST(ExactJammer, ExactAttackerMatchesBruteForceOnRandomGraphs) {
  std::mt19937 rng(12345);
  int compared = 0;
  for (int g = 0; g < 24; ++g) {
    const int top = 1 + static_cast<int>(rng() % 3);
    const int bottom = 3 + static_cast<int>(rng() % 4);
    const bool cutoff = g % 3 == 0;  // some links then have weight 0
    auto model = testing::MakeRandomModel(rng, top, bottom, 0.45, cutoff ? 3.0 : 2.5, cutoff);
    CheckAgainstBruteForce(model, cutoff, "graph " + std::to_string(g), compared,
                           {RandomList(*model, rng)});
  }
  EXPECT_GT(compared, 24 * 8);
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
  EXPECT_EQ(
      ExactJammer(model, 2, TargetSet::kCrossLayer).Targets(model->initial_positions()).size(),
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
  auto model = std::make_shared<Model>(layers, std::vector<std::string>{"a.1", "a.2", "a.3", "a.4"},
                                       x, links, 0.1,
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
  EXPECT_EQ(ExactJammer(model, 1, TargetSet::kAll, CutSearch::kEnumerate)
                .BestResponse(MasState(x))
                .evaluations,
            3);
}

// A wheel: a hub and `rim` robots on a regular polygon, rim links and spokes
// of equal length each, so every rim cut ties with every other (and spokes
// with spokes); many ψ-cuts disconnect (λ₂ = 0 ties to rounding). The winner
// must be the lexicographically first tying subset, in both searches.
std::shared_ptr<const Model> MakeWheel(int rim) {
  std::vector<Layer> layers = {Layer{"a", 0.0, 0.1, {}}};
  std::vector<std::string> ids;
  Eigen::MatrixXd x(rim + 1, 3);
  for (int r = 0; r <= rim; ++r) {
    layers[0].robots.push_back(r);
    ids.push_back("a." + std::to_string(r + 1));
    const double t = 2.0 * M_PI * r / rim;
    x.row(r) << (r == rim ? 0.0 : 1.3 * std::cos(t)), (r == rim ? 0.0 : 1.3 * std::sin(t)), 0.0;
  }
  std::vector<Link> links;
  for (int r = 0; r < rim; ++r) {
    const int a = r, b = (r + 1) % rim;
    links.push_back({std::min(a, b), std::max(a, b), LinkKind::kInLayer, false});
  }
  for (int r = 0; r < rim; ++r) links.push_back({r, rim, LinkKind::kInLayer, false});
  return std::make_shared<Model>(layers, ids, x, links, 0.1,
                                 std::make_shared<ExponentialDecay>(0.1, 2, 6, false, false));
}

TEST(ExactJammer, TiesGoToTheLexicographicallyFirstSubsetInBothSearches) {
  for (int rim : {4, 5, 6}) {
    auto model = MakeWheel(rim);
    int compared = 0;
    CheckAgainstBruteForce(model, false, "wheel " + std::to_string(rim), compared,
                           {TargetSpec::List({1, 2, rim, rim + 2})});
    EXPECT_EQ(compared, 9);  // all, in-layer and the list for ψ = 1..3; no cross-layer links
  }
}

// Larger random graphs, where the bounds do prune: still exactly the brute
// force, with fewer eigen-solves than subsets.
TEST(ExactJammer, BranchAndBoundMatchesBruteForceAndPrunesOnDenserGraphs) {
  std::mt19937 rng(777);
  long solves = 0, subsets = 0;
  for (int g = 0; g < 6; ++g) {
    auto model = testing::MakeRandomModel(rng, 4, 6, 0.8, 2.0, false);
    const Eigen::MatrixXd& x = model->initial_positions();
    const std::vector<double> w = RefWeights(*model, x, false);
    const std::vector<int> targets = RefTargets(*model, w, TargetSet::kAll);
    for (int budget = 1; budget <= 3; ++budget) {
      SCOPED_TRACE("graph " + std::to_string(g) + " budget " + std::to_string(budget));
      Brute brute;
      std::vector<bool> cut(model->links().size(), false);
      Recurse(*model, w, targets, 0, budget, cut, brute);
      CheckExact(model, MasState(x), w, TargetSet::kAll, budget, CutSearch::kBranchAndBound, brute);
      const AttackResponse r =
          ExactJammer(model, budget, TargetSet::kAll).BestResponse(MasState(x));
      solves += r.evaluations;
      subsets += brute.subsets;
    }
  }
  EXPECT_LT(solves * 3, subsets);
}

// Links at weight 0 (as `cutoff_beyond_c2` makes them) are no candidates;
// with fewer candidates than ψ every attacker cuts them all and says so.
TEST(ExactJammer, FewerCandidatesThanTheBudgetLowersItExplicitly) {
  auto model = testing::MakeCase1Model();
  const Eigen::MatrixXd& x = model->initial_positions();
  std::vector<double> w = RefWeights(*model, x, false);
  const std::vector<int> cross = RefTargets(*model, w, TargetSet::kCrossLayer);
  ASSERT_GE(cross.size(), 3u);
  for (size_t k = 2; k < cross.size(); ++k) w[cross[k]] = 0.0;  // only two left
  const Eigen::VectorXd wv = Eigen::Map<const Eigen::VectorXd>(w.data(), w.size());
  const double expected = RefLambda2After(*model, w, {cross[0], cross[1]});
  std::vector<std::unique_ptr<JammingAttacker>> attackers;
  attackers.push_back(std::make_unique<ExactJammer>(model, 3, TargetSet::kCrossLayer));
  attackers.push_back(
      std::make_unique<ExactJammer>(model, 3, TargetSet::kCrossLayer, CutSearch::kEnumerate));
  attackers.push_back(
      std::make_unique<GreedyJammer>(model, 3, TargetSet::kCrossLayer, false, true));
  attackers.push_back(
      std::make_unique<GreedyJammer>(model, 3, TargetSet::kCrossLayer, true, false));
  for (const auto& a : attackers) {
    const AttackResponse r = a->BestResponseGiven(wv);
    EXPECT_EQ(dynamic_cast<const LinkCut&>(*r.action).links(),
              (std::vector<int>{cross[0], cross[1]}));
    EXPECT_NEAR(r.value, expected, 1e-12);
    EXPECT_EQ(r.details["budget"], 3);
    EXPECT_EQ(r.details["cut"], 2);
    EXPECT_EQ(r.details["candidates"], 2);
    EXPECT_EQ(r.details["budget_lowered"], true);
  }
  const AttackResponse full = ExactJammer(model, 2, TargetSet::kCrossLayer).BestResponseGiven(wv);
  EXPECT_FALSE(full.details.contains("budget_lowered"));
}

TEST(ExactJammer, SubsetCountsAreBinomialsAndSaturateInsteadOfOverflowing) {
  for (int n = 0; n <= 40; ++n)
    for (int k = 0; k <= 5; ++k) EXPECT_EQ(Binomial(n, k), testing::Binomial(n, k)) << n << " " << k;
  EXPECT_EQ(Binomial(435, 3), 13624345);
  EXPECT_EQ(Binomial(5000, 10), std::numeric_limits<long>::max());
}

}  // namespace
}  // namespace gig::mas
