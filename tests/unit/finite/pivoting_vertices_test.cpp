// Vertex enumeration by lexicographic pivoting against the brute force over
// every constraint subset (gig/finite/polytope_vertices.h), a second method:
// the same label sets on the best-response polytopes of random games, many of
// them degenerate; and the equilibria found through it are the brute force's
// list, in the same order and to the last bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/pivoting_vertices.h"
#include "gig/finite/polytope_vertices.h"

namespace gig::finite {
namespace {

std::set<std::vector<int>> BruteForceLabelSets(const Eigen::MatrixXd& g, const Eigen::VectorXd& h) {
  std::set<std::vector<int>> sets;
  for (const PolytopeVertex& v : EnumerateVertices(g, h)) sets.insert(v.tight);
  return sets;
}

std::set<std::vector<int>> PivotedLabelSets(const PivotedVertices& v, int label_count) {
  std::set<std::vector<int>> sets;
  for (std::size_t k = 0; k < v.labels.size(); ++k) {
    std::vector<int> labels;
    for (int l = 0; l < label_count; ++l)
      if ((v.labels[k][l / 64] >> (l % 64)) & 1) labels.push_back(l);
    sets.insert(labels);
  }
  return sets;
}

struct Sets {
  std::set<std::vector<int>> pivoted, brute;
  std::size_t vertices = 0, bases = 0;
};

// P's vertices both ways (labels as the rows of the brute force's P).
Sets RowPolytope(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const BestResponsePolytopes bp = MakeBestResponsePolytopes(a, b);
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  std::vector<int> labels(m + n);
  std::iota(labels.begin(), labels.end(), 0);
  const PivotedVertices v = EnumerateVerticesByPivoting(bp.p_matrix.bottomRows(n), labels, m + n);
  return {PivotedLabelSets(v, m + n), BruteForceLabelSets(bp.p_matrix, bp.p_rhs), v.labels.size(),
          v.bases};
}

// The same games as the lrsnash comparison's sizes and ranges, other seeds.
TEST(FinitePivotingVerticesTest, LabelSetsEqualTheBruteForcesOnRandomGames) {
  int degenerate = 0, games = 0;
  std::uint64_t seed = 101;
  for (auto [m, n] : std::vector<std::pair<int, int>>{
           {1, 1}, {1, 5}, {4, 1}, {2, 2}, {3, 3}, {3, 6}, {5, 4}, {6, 6}, {7, 7}, {4, 8}})
    for (auto [lo, hi] : std::vector<std::pair<int, int>>{{0, 1}, {0, 4}, {1, 9}, {-50, 50}}) {
      const NormalFormGame game = RandomIntegerGame({m, n}, lo, hi, seed++);
      SCOPED_TRACE(std::to_string(m) + "×" + std::to_string(n) + " seed " + std::to_string(seed - 1));
      // P of (A, B) and P of (Bᵀ, Aᵀ), which is Q of (A, B) with the players swapped.
      for (bool swap : {false, true}) {
        const Eigen::MatrixXd a = swap ? Eigen::MatrixXd(game.ColumnPayoffs().transpose())
                                       : game.RowPayoffs();
        const Eigen::MatrixXd b = swap ? Eigen::MatrixXd(game.RowPayoffs().transpose())
                                       : game.ColumnPayoffs();
        const Sets s = RowPolytope(a, b);
        EXPECT_EQ(s.pivoted, s.brute);
        EXPECT_EQ(s.vertices, s.pivoted.size());  // each vertex once
        EXPECT_GE(s.bases, s.vertices);
        ++games;
        for (const auto& t : s.brute) degenerate += static_cast<int>(t.size()) > a.rows();
      }
    }
  EXPECT_GE(degenerate, games / 3) << "the sample must exercise degenerate vertices";
}

// A generic game (real payoffs): a simple polytope, one basis per vertex.
TEST(FinitePivotingVerticesTest, NondegeneratePolytopeHasOneBasisPerVertex) {
  const NormalFormGame game = RandomRealGame({6, 6}, 0.0, 1.0, 3);
  const Sets s = RowPolytope(game.RowPayoffs(), game.ColumnPayoffs());
  EXPECT_EQ(s.pivoted, s.brute);
  EXPECT_EQ(s.bases, s.vertices);
}

// Constant payoffs: P is a simplex whose facet Σx ≤ 1 is repeated n times
// (every vertex but 0 degenerate); the 4×4 identity: 15 equilibria.
TEST(FinitePivotingVerticesTest, StructuredDegenerateGames) {
  const Eigen::MatrixXd constant = Eigen::MatrixXd::Constant(3, 4, 2.0);
  Sets s = RowPolytope(constant, constant);
  EXPECT_EQ(s.pivoted, s.brute);
  EXPECT_EQ(s.vertices, 4u);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(4, 4);
  s = RowPolytope(identity, identity);
  EXPECT_EQ(s.pivoted, s.brute);
}

void ExpectSameList(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const std::vector<BimatrixEquilibrium> fast = EnumerateExtremeEquilibria(a, b);
  const std::vector<BimatrixEquilibrium> brute = EnumerateExtremeEquilibriaBySubsets(a, b);
  ASSERT_EQ(fast.size(), brute.size());
  for (std::size_t k = 0; k < fast.size(); ++k) {
    // Bit for bit: run.json records these.
    EXPECT_EQ(fast[k].row, brute[k].row) << "equilibrium " << k;
    EXPECT_EQ(fast[k].column, brute[k].column) << "equilibrium " << k;
    EXPECT_EQ(fast[k].row_payoff, brute[k].row_payoff);
    EXPECT_EQ(fast[k].column_payoff, brute[k].column_payoff);
  }
}

TEST(FinitePivotingVerticesTest, EquilibriaAreTheBruteForcesListInItsOrder) {
  std::uint64_t seed = 501;
  for (auto [m, n] : std::vector<std::pair<int, int>>{
           {1, 4}, {5, 1}, {2, 2}, {3, 3}, {4, 6}, {6, 4}, {7, 7}, {8, 8}, {1, 66}})
    for (auto [lo, hi] : std::vector<std::pair<int, int>>{{0, 1}, {0, 4}, {1, 9}, {-50, 50}}) {
      SCOPED_TRACE(std::to_string(m) + "×" + std::to_string(n) + " seed " + std::to_string(seed));
      const NormalFormGame game = RandomIntegerGame({m, n}, lo, hi, seed++);
      ExpectSameList(game.RowPayoffs(), game.ColumnPayoffs());
    }
  const Eigen::MatrixXd constant = Eigen::MatrixXd::Constant(3, 4, 2.0);
  ExpectSameList(constant, constant);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(5, 5);
  ExpectSameList(identity, identity);
}

// The lexicographically feasible bases of {z ≥ 0, M z ≤ 1}, counted over
// every choice of k of the d + k variables (z, then the slacks): B nonsingular
// and every row of [B⁻¹1  B⁻¹] lexicographically positive. They are the
// vertices of the perturbed polytope, whose graph is connected, so the search
// must visit each of them once, however it finds their neighbours.
std::size_t LexicographicallyFeasibleBases(const Eigen::MatrixXd& m) {
  const int k = static_cast<int>(m.rows()), d = static_cast<int>(m.cols());
  Eigen::MatrixXd full(k, d + k);
  full << m, Eigen::MatrixXd::Identity(k, k);
  std::vector<bool> chosen(d + k, false);
  std::fill(chosen.end() - k, chosen.end(), true);
  std::size_t count = 0;
  do {
    Eigen::MatrixXd basis(k, k);
    for (int v = 0, c = 0; v < d + k; ++v)
      if (chosen[v]) basis.col(c++) = full.col(v);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(basis);
    if (lu.rank() < k) continue;
    Eigen::MatrixXd rows(k, k + 1);
    rows << lu.solve(Eigen::VectorXd::Ones(k)), lu.inverse();
    bool positive = true;
    for (int i = 0; i < k && positive; ++i) {
      int j = 0;
      while (j <= k && std::abs(rows(i, j)) <= 1e-9) ++j;
      positive = j <= k && rows(i, j) > 0.0;
    }
    count += positive;
  } while (std::next_permutation(chosen.begin(), chosen.end()));
  return count;
}

TEST(FinitePivotingVerticesTest, VisitsEveryLexicographicallyFeasibleBasisOnce) {
  std::uint64_t seed = 301;
  std::size_t more_bases_than_vertices = 0;
  for (auto [m, n] : std::vector<std::pair<int, int>>{{2, 3}, {3, 3}, {4, 4}, {5, 4}, {4, 6}, {5, 5}})
    for (auto [lo, hi] : std::vector<std::pair<int, int>>{{0, 1}, {0, 4}, {1, 9}}) {
      const NormalFormGame game = RandomIntegerGame({m, n}, lo, hi, seed++);
      SCOPED_TRACE(std::to_string(m) + "×" + std::to_string(n) + " seed " + std::to_string(seed - 1));
      const BestResponsePolytopes bp = MakeBestResponsePolytopes(game.RowPayoffs(), game.ColumnPayoffs());
      // P's rows B⁺ᵀ (labels as in RowPolytope), Q's rows A⁺.
      for (const Eigen::MatrixXd& matrix : {Eigen::MatrixXd(bp.p_matrix.bottomRows(n)),
                                            Eigen::MatrixXd(bp.q_matrix.topRows(m))}) {
        std::vector<int> labels(matrix.rows() + matrix.cols());
        std::iota(labels.begin(), labels.end(), 0);
        const PivotedVertices v = EnumerateVerticesByPivoting(matrix, labels, m + n);
        EXPECT_EQ(v.bases, LexicographicallyFeasibleBases(matrix));
        more_bases_than_vertices += v.bases > v.labels.size();
      }
    }
  EXPECT_GE(more_bases_than_vertices, 10u) << "the sample must have degenerate vertices";
}

TEST(FinitePivotingVerticesTest, RefusesWhatIsNotABestResponsePolytope) {
  const std::vector<int> labels{0, 1, 2, 3};
  EXPECT_THROW(EnumerateVerticesByPivoting(Eigen::MatrixXd::Zero(2, 2), labels, 4), Error);
  EXPECT_THROW(EnumerateVerticesByPivoting(Eigen::MatrixXd::Ones(2, 2), {0, 1, 2, 2}, 4), Error);
  EXPECT_THROW(EnumerateVerticesByPivoting(Eigen::MatrixXd::Ones(2, 2), {0, 1, 2}, 4), Error);
}

}  // namespace
}  // namespace gig::finite
