// The greedy jammers (paper §6.A) against an own implementation of the rule
// (own Laplacian, own Fiedler vector with Eigen) and against the brute-force
// optimum: greedy is never better than exact, and the gap it reports is the
// difference of the two values.
#include "jamming_greedy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "gig/mas/state.h"
#include "jamming_exact.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::RefLaplacian;

std::vector<double> RefWeights(const Model& m, const Eigen::MatrixXd& x) {
  const testing::PaperWeight f;
  std::vector<double> w;
  for (const auto& l : m.links()) w.push_back(f.Value((x.row(l.i) - x.row(l.j)).squaredNorm()));
  return w;
}

Eigen::MatrixXd RefLaplacianWithout(const Model& m, const std::vector<double>& w,
                                    const std::vector<int>& cut) {
  std::vector<std::pair<int, int>> edges;
  std::vector<double> ew;
  for (size_t l = 0; l < m.links().size(); ++l)
    if (std::find(cut.begin(), cut.end(), static_cast<int>(l)) == cut.end()) {
      edges.emplace_back(m.links()[l].i, m.links()[l].j);
      ew.push_back(w[l]);
    }
  return RefLaplacian(m.num_robots(), edges, ew);
}

// The links of `among` ranked by w(u_a − u_b)², u the Fiedler vector of `l`;
// false when the ranking's first `k` are not separated from the rest by 1e-9
// (or λ₂ is repeated), i.e. when the rule leaves the choice open.
bool RefRank(const Model& m, const std::vector<double>& w, const Eigen::MatrixXd& l,
             const std::vector<int>& among, int k, std::vector<int>& top) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(l);
  if (eig.eigenvalues()(2) - eig.eigenvalues()(1) < 1e-9) return false;
  const Eigen::VectorXd u = eig.eigenvectors().col(1);
  std::vector<std::pair<double, int>> s;
  for (int e : among) {
    const double d = u(m.links()[e].i) - u(m.links()[e].j);
    s.emplace_back(w[e] * d * d, e);
  }
  std::sort(s.begin(), s.end(), [](auto x, auto y) { return x.first > y.first; });
  if (k < static_cast<int>(s.size()) && s[k - 1].first - s[k].first < 1e-9) return false;
  top.clear();
  for (int i = 0; i < k; ++i) top.push_back(s[i].second);
  std::sort(top.begin(), top.end());
  return true;
}

// The least λ₂ over every k-subset of `targets`, by own recursion.
double RefOptimum(const Model& m, const std::vector<double>& w, const std::vector<int>& targets,
                  size_t next, int k, std::vector<int>& cut) {
  if (k == 0) return testing::RefLambda2(RefLaplacianWithout(m, w, cut));
  if (targets.size() - next < static_cast<size_t>(k))
    return std::numeric_limits<double>::infinity();
  cut.push_back(targets[next]);
  const double with = RefOptimum(m, w, targets, next + 1, k - 1, cut);
  cut.pop_back();
  return std::min(with, RefOptimum(m, w, targets, next + 1, k, cut));
}

TEST(GreedyJammer, FollowsTheRuleNeverBeatsExactAndReportsTheGap) {
  std::mt19937 rng(2024);
  int rule_checked = 0, iterative_checked = 0, cases = 0;
  double total_gap = 0.0;
  for (int g = 0; g < 16; ++g) {
    auto model = testing::MakeRandomModel(rng, 2 + g % 2, 4 + g % 3, 0.6, 2.5, false);
    const Eigen::MatrixXd& x = model->initial_positions();
    const MasState state(x);
    const std::vector<double> w = RefWeights(*model, x);
    for (TargetSet ts : {TargetSet::kAll, TargetSet::kCrossLayer, TargetSet::kInLayer}) {
      const std::vector<int> targets = ExactJammer(model, 1, ts).Targets(x);
      for (int budget = 1; budget <= 3 && budget <= static_cast<int>(targets.size()); ++budget) {
        SCOPED_TRACE("graph " + std::to_string(g) + " budget " + std::to_string(budget));
        std::vector<int> scratch;
        const double optimum = RefOptimum(*model, w, targets, 0, budget, scratch);
        for (bool iterative : {false, true}) {
          const GreedyJammer greedy(model, budget, ts, iterative, /*report_gap=*/true);
          const AttackResponse r = greedy.BestResponse(state);
          const auto& cut = dynamic_cast<const LinkCut&>(*r.action).links();
          ASSERT_EQ(static_cast<int>(cut.size()), budget);
          EXPECT_NEAR(r.value, testing::RefLambda2(RefLaplacianWithout(*model, w, cut)), 1e-9);
          EXPECT_GE(r.value, optimum - 1e-9);  // never better than the exact attack
          EXPECT_NEAR(r.details["exact_value"].get<double>(), optimum, 1e-9);
          EXPECT_EQ(r.details["gap"].get<double>(),
                    r.value - r.details["exact_value"].get<double>());
          EXPECT_GE(r.details["gap"].get<double>(), 0.0);
          EXPECT_EQ(r.evaluations, iterative ? budget + 1 : 2);
          total_gap += r.details["gap"].get<double>();
          // The rule itself, where it leaves no choice open.
          std::vector<int> expected, left = targets, removed;
          bool decided = true;
          if (!iterative) {
            decided =
                RefRank(*model, w, RefLaplacianWithout(*model, w, {}), targets, budget, expected);
          } else {
            for (int round = 0; round < budget && decided; ++round) {
              std::vector<int> pick;
              decided = RefRank(*model, w, RefLaplacianWithout(*model, w, removed), left, 1, pick);
              if (!decided) break;
              removed.push_back(pick[0]);
              left.erase(std::find(left.begin(), left.end(), pick[0]));
            }
            expected = removed;
            std::sort(expected.begin(), expected.end());
          }
          if (decided) {
            EXPECT_EQ(cut, expected);
            ++(iterative ? iterative_checked : rule_checked);
          }
          ++cases;
        }
      }
    }
  }
  EXPECT_GT(rule_checked, cases / 4);
  EXPECT_GT(iterative_checked, cases / 4);
  EXPECT_GT(total_gap, 0.0);  // the heuristic is not always optimal on these graphs
}

TEST(GreedyJammer, WithoutReportGapItComputesNoExactAttack) {
  auto model = testing::MakeCase1Model();
  const GreedyJammer greedy(model, 2, TargetSet::kAll, false, false);
  const AttackResponse r = greedy.BestResponse(MasState(model->initial_positions()));
  EXPECT_FALSE(r.details.contains("gap"));
  EXPECT_EQ(r.evaluations, 2);
}

}  // namespace
}  // namespace gig::mas
