#include "gig/finite/equilibrium_enumeration.h"

#include <cstdint>
#include <vector>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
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
  std::vector<int> r;
  for (int k = first; k < end; ++k) r.push_back(k);
  return r;
}

// x ∪ y is every label.
bool CoversAll(const LabelSet& x, const LabelSet& y, const LabelSet& all) {
  for (std::size_t w = 0; w < all.size(); ++w)
    if ((x[w] | y[w]) != all[w]) return false;
  return true;
}

}  // namespace

std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibria(const Eigen::MatrixXd& a,
                                                            const Eigen::MatrixXd& b,
                                                            const VertexOptions& options) {
  const BestResponsePolytopes polytopes = MakeBestResponsePolytopes(a, b);
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  const std::vector<PolytopeVertex> p = EnumerateVertices(polytopes.p_matrix, polytopes.p_rhs, options);
  const std::vector<PolytopeVertex> q = EnumerateVertices(polytopes.q_matrix, polytopes.q_rhs, options);
  const LabelSet all = Labels(Range(0, m + n), m + n);
  // The zero vertex of P carries exactly the labels 0..m−1 and that of Q
  // exactly m..m+n−1: excluding them by label set excludes (0, 0) only.
  const LabelSet p_zero = Labels(Range(0, m), m + n), q_zero = Labels(Range(m, m + n), m + n);
  std::vector<LabelSet> q_bits;
  for (const PolytopeVertex& v : q) q_bits.push_back(Labels(v.tight, m + n));

  std::vector<BimatrixEquilibrium> equilibria;
  for (const PolytopeVertex& x : p) {
    ThrowIfStopRequested();
    const LabelSet x_bits = Labels(x.tight, m + n);
    if (x_bits == p_zero) continue;
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (!CoversAll(x_bits, q_bits[k], all) || q_bits[k] == q_zero) continue;
      BimatrixEquilibrium e;
      e.row = ToProbabilities(x.point);
      e.column = ToProbabilities(q[k].point);
      e.row_payoff = e.row.dot(a * e.column);
      e.column_payoff = e.row.dot(b * e.column);
      equilibria.push_back(std::move(e));
    }
  }
  return equilibria;
}

}  // namespace gig::finite
