#include "gig/finite/equilibrium_enumeration.h"

#include <cstdint>
#include <vector>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/stopping.h"

namespace gig::finite {
namespace {

// The labels of a vertex as a bit set (m + n ≤ 64 is checked by the caller).
std::uint64_t LabelBits(const PolytopeVertex& v) {
  std::uint64_t bits = 0;
  for (int r : v.tight) bits |= std::uint64_t{1} << r;
  return bits;
}

}  // namespace

std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibria(const Eigen::MatrixXd& a,
                                                            const Eigen::MatrixXd& b,
                                                            const VertexOptions& options) {
  const BestResponsePolytopes polytopes = MakeBestResponsePolytopes(a, b);
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  if (m + n > 64) throw Error("equilibrium enumeration: more than 64 actions in all");
  const std::vector<PolytopeVertex> p = EnumerateVertices(polytopes.p_matrix, polytopes.p_rhs, options);
  const std::vector<PolytopeVertex> q = EnumerateVertices(polytopes.q_matrix, polytopes.q_rhs, options);
  const std::uint64_t all = (m + n == 64) ? ~std::uint64_t{0} : (std::uint64_t{1} << (m + n)) - 1;
  // The zero vertex of P carries exactly the labels 0..m−1 and that of Q
  // exactly m..m+n−1: excluding them by label set excludes (0, 0) only.
  const std::uint64_t p_zero = (std::uint64_t{1} << m) - 1, q_zero = all & ~p_zero;
  std::vector<std::uint64_t> q_bits;
  for (const PolytopeVertex& v : q) q_bits.push_back(LabelBits(v));

  std::vector<BimatrixEquilibrium> equilibria;
  for (const PolytopeVertex& x : p) {
    ThrowIfStopRequested();
    const std::uint64_t x_bits = LabelBits(x);
    if (x_bits == p_zero) continue;
    for (std::size_t k = 0; k < q.size(); ++k) {
      if ((x_bits | q_bits[k]) != all || q_bits[k] == q_zero) continue;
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
