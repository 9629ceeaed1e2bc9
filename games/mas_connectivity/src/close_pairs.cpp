#include "close_pairs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace gig::mas {

namespace {

// The robots in square cells of side at least `reach` in the (x, y) plane.
class PlaneGrid {
 public:
  PlaneGrid(const Eigen::MatrixXd& x, double reach) : x_(x) {
    const int n = static_cast<int>(x.rows());
    x0_ = x.col(0).minCoeff();
    y0_ = x.col(1).minCoeff();
    const double extent = std::max(x.col(0).maxCoeff() - x0_, x.col(1).maxCoeff() - y0_);
    // Cells wider than `reach` are still correct, only coarser: at most 2²⁰
    // per axis, so that a cell's index fits in its key.
    side_ = std::max(reach, extent / static_cast<double>(1 << 20));
    cells_.reserve(static_cast<std::size_t>(n));
    for (int r = 0; r < n; ++r) cells_[Key(Cell(r, 0), Cell(r, 1))].push_back(r);
  }

  // Calls visit(b) for every robot b in a's cell and the 8 around it.
  template <typename Visit>
  void ForEachNeighbour(int a, Visit&& visit) const {
    const std::int64_t cx = Cell(a, 0), cy = Cell(a, 1);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        if (cx + dx < 0 || cy + dy < 0) continue;
        const auto it = cells_.find(Key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int b : it->second) visit(b);
      }
  }

 private:
  std::int64_t Cell(int r, int axis) const {
    return static_cast<std::int64_t>(std::floor((x_(r, axis) - (axis == 0 ? x0_ : y0_)) / side_));
  }
  static std::int64_t Key(std::int64_t cx, std::int64_t cy) { return (cx << 22) | cy; }

  const Eigen::MatrixXd& x_;
  double x0_ = 0.0, y0_ = 0.0, side_ = 1.0;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace

std::optional<std::pair<int, int>> FirstTooClosePair(
    const Eigen::MatrixXd& x, double reach,
    const std::function<double(int, int)>& min_distance) {
  const int n = static_cast<int>(x.rows());
  if (n < 2 || !(reach > 0.0)) return std::nullopt;  // no distance to keep
  const PlaneGrid grid(x, reach);
  for (int a = 0; a < n; ++a) {
    int first = -1;
    grid.ForEachNeighbour(a, [&](int b) {
      if (b <= a || (first >= 0 && b >= first)) return;
      if ((x.row(a) - x.row(b)).norm() < min_distance(a, b) - 1e-12) first = b;
    });
    if (first >= 0) return std::make_pair(a, first);
  }
  return std::nullopt;
}

void ForEachPairNear(const Eigen::MatrixXd& x, double reach, const std::vector<int>& from,
                     const std::function<void(int, int)>& visit) {
  if (x.rows() < 2 || !(reach > 0.0)) return;
  const PlaneGrid grid(x, reach);
  std::vector<bool> in_from(static_cast<std::size_t>(x.rows()), false);
  for (int a : from) in_from[a] = true;
  for (int a : from)
    grid.ForEachNeighbour(a, [&](int b) {
      if (b != a && !(in_from[b] && b < a)) visit(a, b);  // a pair within `from` once
    });
}

}  // namespace gig::mas
