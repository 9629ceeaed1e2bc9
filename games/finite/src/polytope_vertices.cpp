#include "gig/finite/polytope_vertices.h"

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "gig/error.h"
#include "gig/stopping.h"

namespace gig::finite {

namespace {

// The rank check: pivots below 1e-11 of the largest make rows dependent (the
// default threshold scales with machine epsilon only).
constexpr double kRankThreshold = 1e-11;

// The point where the d rows of `square` hold with equality, with its tight
// set, if they are independent and the point satisfies every constraint.
std::optional<PolytopeVertex> SolveSquare(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
                                          const Eigen::MatrixXd& square, const Eigen::VectorXd& rhs,
                                          double tolerance) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(square);
  lu.setThreshold(kRankThreshold);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::VectorXd z = lu.solve(rhs);
  if (!z.allFinite()) return std::nullopt;
  const double z_size = z.cwiseAbs().maxCoeff();
  std::vector<int> tight;
  for (int r = 0; r < static_cast<int>(g.rows()); ++r) {
    const double slack = h[r] - g.row(r).dot(z);
    const double scale = std::abs(h[r]) + g.row(r).cwiseAbs().sum() * z_size;
    if (std::abs(slack) <= tolerance * scale)
      tight.push_back(r);
    else if (slack < 0.0)
      return std::nullopt;
  }
  return PolytopeVertex{z, std::move(tight)};
}

// Whether the rows `rows` of g are independent (the same rank check).
bool Independent(const Eigen::MatrixXd& g, const std::vector<int>& rows) {
  Eigen::MatrixXd picked(static_cast<Eigen::Index>(rows.size()), g.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) picked.row(static_cast<Eigen::Index>(i)) = g.row(rows[i]);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(picked);
  lu.setThreshold(kRankThreshold);
  return lu.rank() == static_cast<Eigen::Index>(rows.size());
}

}  // namespace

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
    if (std::optional<PolytopeVertex> v = SolveSquare(g, h, square, rhs, options.tolerance);
        v && seen.insert(v->tight).second)
      vertices.push_back(std::move(*v));
    // Next subset in lexicographic order.
    int i = d - 1;
    while (i >= 0 && subset[i] == rows - d + i) --i;
    if (i < 0) break;
    ++subset[i];
    for (int j = i + 1; j < d; ++j) subset[j] = subset[j - 1] + 1;
  }
  return vertices;
}

std::optional<SolvedVertex> SolveVertex(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
                                        const std::vector<int>& tight,
                                        const VertexOptions& options) {
  const int d = static_cast<int>(g.cols());
  if (static_cast<int>(tight.size()) < d) return std::nullopt;
  const auto solve = [&](const std::vector<int>& subset) -> std::optional<SolvedVertex> {
    Eigen::MatrixXd square(d, d);
    Eigen::VectorXd rhs(d);
    for (int i = 0; i < d; ++i) {
      square.row(i) = g.row(subset[i]);
      rhs[i] = h[subset[i]];
    }
    std::optional<PolytopeVertex> v = SolveSquare(g, h, square, rhs, options.tolerance);
    if (!v) return std::nullopt;
    return SolvedVertex{std::move(*v), subset};
  };
  // The lexicographically first independent d-subset is the greedy one
  // (the rows' independence is a matroid): each row in turn, kept when
  // independent of those kept.
  std::vector<int> subset;
  for (int r : tight) {
    if (static_cast<int>(subset.size()) == d) break;
    subset.push_back(r);
    if (!Independent(g, subset)) subset.pop_back();
  }
  if (static_cast<int>(subset.size()) == d) {
    if (std::optional<SolvedVertex> v = solve(subset)) return v;
  }
  // The rank checks of growing and square systems can disagree within
  // rounding: then the subsets of `tight` in order, as the brute force does.
  const int t = static_cast<int>(tight.size());
  if (BinomialSaturating(t, d) > options.max_subsets) return std::nullopt;
  std::vector<int> index(d);
  for (int i = 0; i < d; ++i) index[i] = i;
  for (;;) {
    for (int i = 0; i < d; ++i) subset[i] = tight[index[i]];
    if (std::optional<SolvedVertex> v = solve(subset)) return v;
    int i = d - 1;
    while (i >= 0 && index[i] == t - d + i) --i;
    if (i < 0) return std::nullopt;
    ++index[i];
    for (int j = i + 1; j < d; ++j) index[j] = index[j - 1] + 1;
  }
}

}  // namespace gig::finite
