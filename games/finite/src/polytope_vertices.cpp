#include "gig/finite/polytope_vertices.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "gig/error.h"
#include "gig/stopping.h"

namespace gig::finite {

std::size_t BinomialSaturating(int n, int k) {
  if (k < 0 || k > n) return 0;
  k = std::min(k, n - k);
  std::size_t c = 1;
  for (int i = 1; i <= k; ++i) {
    // c·(n−k+i)/i is exact at each step (it is C(n−k+i, i)).
    const std::size_t f = static_cast<std::size_t>(n - k + i);
    if (c > std::numeric_limits<std::size_t>::max() / f)
      return std::numeric_limits<std::size_t>::max();
    c = c * f / static_cast<std::size_t>(i);
  }
  return c;
}

std::vector<PolytopeVertex> EnumerateVertices(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
                                              const VertexOptions& options) {
  const int rows = static_cast<int>(g.rows()), d = static_cast<int>(g.cols());
  if (h.size() != rows) throw Error("vertex enumeration: G and h have different row counts");
  if (!g.allFinite() || !h.allFinite())
    throw Error("vertex enumeration: a coefficient is not a finite number");
  if (!(options.tolerance > 0.0) || !(options.tolerance < 1e-3))
    throw Error("vertex enumeration: the tolerance must lie in (0, 1e-3)");
  if (d == 0 || rows < d) return {};
  const std::size_t subsets = BinomialSaturating(rows, d);
  if (subsets > options.max_subsets)
    throw Error("vertex enumeration: " + std::to_string(rows) + " constraints in dimension " +
                std::to_string(d) + " make C(" + std::to_string(rows) + ", " +
                std::to_string(d) + ") subsets, more than the limit " +
                std::to_string(options.max_subsets));

  std::vector<PolytopeVertex> vertices;
  std::set<std::vector<int>> seen;  // tight sets of the vertices found
  std::vector<int> subset(d);
  for (int i = 0; i < d; ++i) subset[i] = i;
  Eigen::MatrixXd square(d, d);
  Eigen::VectorXd rhs(d);
  for (;;) {
    ThrowIfStopRequested();  // up to max_subsets of them
    for (int i = 0; i < d; ++i) {
      square.row(i) = g.row(subset[i]);
      rhs[i] = h[subset[i]];
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(square);
    // The rank check: pivots below 1e-11 of the largest make the subset
    // dependent (the default threshold scales with machine epsilon only).
    lu.setThreshold(1e-11);
    if (lu.isInvertible()) {
      const Eigen::VectorXd z = lu.solve(rhs);
      bool feasible = z.allFinite();
      const double z_size = feasible ? z.cwiseAbs().maxCoeff() : 0.0;
      std::vector<int> tight;
      for (int r = 0; r < rows && feasible; ++r) {
        const double slack = h[r] - g.row(r).dot(z);
        const double scale = std::abs(h[r]) + g.row(r).cwiseAbs().sum() * z_size;
        if (std::abs(slack) <= options.tolerance * scale)
          tight.push_back(r);
        else if (slack < 0.0)
          feasible = false;
      }
      if (feasible && seen.insert(tight).second) vertices.push_back({z, std::move(tight)});
    }
    // Next subset in lexicographic order.
    int i = d - 1;
    while (i >= 0 && subset[i] == rows - d + i) --i;
    if (i < 0) break;
    ++subset[i];
    for (int j = i + 1; j < d; ++j) subset[j] = subset[j - 1] + 1;
  }
  return vertices;
}

}  // namespace gig::finite
