#include "gig/finite/equilibrium_enumeration.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/pivoting_vertices.h"
#include "gig/stopping.h"

namespace gig::finite {
namespace {

// A set of labels 0..count−1 as bits, 64 to a word: any number of actions.
using LabelSet = std::vector<std::uint64_t>;

LabelSet Labels(const std::vector<int>& labels, int count) {
  LabelSet bits((count + 63) / 64, 0);
  for (int r : labels) bits[r / 64] |= std::uint64_t{1} << (r % 64);
  return bits;
}

std::vector<int> Range(int first, int end) {
  std::vector<int> r(static_cast<std::size_t>(std::max(end - first, 0)));
  std::iota(r.begin(), r.end(), first);
  return r;
}

// x ∪ y is every label.
bool CoversAll(const std::uint64_t* x, const std::uint64_t* y, const LabelSet& all) {
  for (std::size_t w = 0; w < all.size(); ++w)
    if ((x[w] | y[w]) != all[w]) return false;
  return true;
}

bool Same(const std::uint64_t* x, const LabelSet& y) { return std::equal(y.begin(), y.end(), x); }

int SetBits(const std::uint64_t* x, int words) {
  int c = 0;
  for (int w = 0; w < words; ++w) c += std::popcount(x[w]);
  return c;
}

std::vector<int> Members(const std::uint64_t* x, int count) {
  std::vector<int> r;
  for (int l = 0; l < count; ++l)
    if ((x[l / 64] >> (l % 64)) & 1) r.push_back(l);
  return r;
}

BimatrixEquilibrium Equilibrium(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  BimatrixEquilibrium e;
  e.row = ToProbabilities(x);
  e.column = ToProbabilities(y);
  e.row_payoff = e.row.dot(a * e.column);
  e.column_payoff = e.row.dot(b * e.column);
  return e;
}

// The pairs (index into p, index into q) of nonzero vertices whose labels
// cover all m + n. A nondegenerate x (m labels) pairs with the q vertex of
// exactly the other n labels, found by hashing, or with a degenerate one;
// a degenerate x is tried against every q vertex.
std::vector<std::pair<std::size_t, std::size_t>> Matches(const BitsetTable& p,
                                                         const BitsetTable& q, int m, int n) {
  const int words = p.words();
  const LabelSet all = Labels(Range(0, m + n), m + n);
  // The zero vertex of P carries exactly the labels 0..m−1 and that of Q
  // exactly m..m+n−1: excluding them by label set excludes (0, 0) only.
  const LabelSet p_zero = Labels(Range(0, m), m + n), q_zero = Labels(Range(m, m + n), m + n);
  std::vector<std::size_t> q_degenerate;
  for (std::size_t k = 0; k < q.size(); ++k)
    if (SetBits(q[k], words) > n) q_degenerate.push_back(k);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  LabelSet complement(words);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if ((i & 1023) == 0) ThrowIfStopRequested();
    const std::uint64_t* x = p[i];
    if (Same(x, p_zero)) continue;
    const auto add = [&](std::size_t k) {
      if (!Same(q[k], q_zero)) pairs.emplace_back(i, k);
    };
    if (SetBits(x, words) > m) {
      for (std::size_t k = 0; k < q.size(); ++k)
        if (CoversAll(x, q[k], all)) add(k);
      continue;
    }
    for (int w = 0; w < words; ++w) complement[w] = all[w] & ~x[w];
    if (const std::size_t k = q.Find(complement.data()); k != BitsetTable::kNone) add(k);
    for (std::size_t k : q_degenerate)
      if (CoversAll(x, q[k], all)) add(k);
  }
  return pairs;
}

// The brute force's solve of the vertices that are in equilibria, each once;
// false when one disagrees with the pivoting on its labels.
bool SolveMatched(const Eigen::MatrixXd& g, const Eigen::VectorXd& h, const BitsetTable& labels,
                  const std::vector<std::size_t>& wanted, int label_count,
                  const VertexOptions& options, std::map<std::size_t, SolvedVertex>& solved) {
  for (std::size_t v : wanted) {
    if (solved.count(v)) continue;
    const std::vector<int> tight = Members(labels[v], label_count);
    std::optional<SolvedVertex> s = SolveVertex(g, h, tight, options);
    if (!s || s->vertex.tight != tight) return false;
    solved.emplace(v, std::move(*s));
  }
  return true;
}

}  // namespace

std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibria(const Eigen::MatrixXd& a,
                                                            const Eigen::MatrixXd& b,
                                                            const VertexOptions& options) {
  const BestResponsePolytopes polytopes = MakeBestResponsePolytopes(a, b);
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  // P = {x ≥ 0, B⁺ᵀx ≤ 1}: x_i ≥ 0 is constraint (label) i, row j of B⁺ᵀ is
  // m + j. Q = {y ≥ 0, A⁺y ≤ 1}: y_j ≥ 0 is m + j, row i of A⁺ is i.
  std::vector<int> p_label(m + n), q_label(m + n);
  std::iota(p_label.begin(), p_label.end(), 0);
  for (int j = 0; j < n; ++j) q_label[j] = m + j;
  for (int i = 0; i < m; ++i) q_label[n + i] = i;
  const PivotedVertices p = EnumerateVerticesByPivoting(polytopes.p_matrix.bottomRows(n),
                                                        p_label, m + n, options.tolerance);
  const PivotedVertices q = EnumerateVerticesByPivoting(polytopes.q_matrix.topRows(m), q_label,
                                                        m + n, options.tolerance);
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = Matches(p.labels, q.labels, m, n);

  std::vector<std::size_t> p_wanted, q_wanted;
  for (const auto& [i, k] : pairs) {
    p_wanted.push_back(i);
    q_wanted.push_back(k);
  }
  std::map<std::size_t, SolvedVertex> p_solved, q_solved;
  if (!SolveMatched(polytopes.p_matrix, polytopes.p_rhs, p.labels, p_wanted, m + n, options,
                    p_solved) ||
      !SolveMatched(polytopes.q_matrix, polytopes.q_rhs, q.labels, q_wanted, m + n, options,
                    q_solved)) {
    // Degenerate within rounding: the brute force decides, where it can.
    const std::size_t subsets = std::max(BinomialSaturating(m + n, m), BinomialSaturating(m + n, n));
    if (subsets > options.max_subsets)
      throw Error("all equilibria: a vertex's labels differ between pivoting and its own solve "
                  "(payoffs tied within the tolerance " + std::to_string(options.tolerance) +
                  "), and the " + std::to_string(m) + "×" + std::to_string(n) +
                  " game is too large to check by its " + std::to_string(subsets) +
                  " constraint subsets");
    return EnumerateExtremeEquilibriaBySubsets(a, b, options);
  }

  // The brute force's order: by the row vertex's subset, then the column vertex's.
  std::vector<std::pair<std::size_t, std::size_t>> ordered = pairs;
  std::sort(ordered.begin(), ordered.end(), [&](const auto& l, const auto& r) {
    const std::vector<int>&lp = p_solved.at(l.first).subset, &rp = p_solved.at(r.first).subset;
    if (lp != rp) return lp < rp;
    return q_solved.at(l.second).subset < q_solved.at(r.second).subset;
  });
  std::vector<BimatrixEquilibrium> equilibria;
  equilibria.reserve(ordered.size());
  for (const auto& [i, k] : ordered)
    equilibria.push_back(
        Equilibrium(a, b, p_solved.at(i).vertex.point, q_solved.at(k).vertex.point));
  return equilibria;
}

std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibriaBySubsets(
    const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const VertexOptions& options) {
  const BestResponsePolytopes polytopes = MakeBestResponsePolytopes(a, b);
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  const std::vector<PolytopeVertex> p = EnumerateVertices(polytopes.p_matrix, polytopes.p_rhs, options);
  const std::vector<PolytopeVertex> q = EnumerateVertices(polytopes.q_matrix, polytopes.q_rhs, options);
  const LabelSet all = Labels(Range(0, m + n), m + n);
  const LabelSet p_zero = Labels(Range(0, m), m + n), q_zero = Labels(Range(m, m + n), m + n);
  std::vector<LabelSet> q_bits;
  for (const PolytopeVertex& v : q) q_bits.push_back(Labels(v.tight, m + n));

  std::vector<BimatrixEquilibrium> equilibria;
  for (const PolytopeVertex& x : p) {
    ThrowIfStopRequested();
    const LabelSet x_bits = Labels(x.tight, m + n);
    if (x_bits == p_zero) continue;
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (!CoversAll(x_bits.data(), q_bits[k].data(), all) || q_bits[k] == q_zero) continue;
      equilibria.push_back(Equilibrium(a, b, x.point, q[k].point));
    }
  }
  return equilibria;
}

}  // namespace gig::finite
