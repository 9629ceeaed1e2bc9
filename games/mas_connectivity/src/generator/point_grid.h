// A uniform grid over the plane for near-neighbour queries on robot
// positions (placement, disk and k-nearest links), so that generating a
// large network costs about the number of robots, not its square.
#pragma once

#include <cmath>
#include <vector>

namespace gig::mas::gen {

struct Point {
  double x = 0, y = 0, z = 0;
};

inline double Distance(const Point& a, const Point& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

class PointGrid {
 public:
  // Cells of side `cell` (> 0) over [x_min, x_max] × [y_min, y_max]; points
  // outside are clamped into the border cells. The cell is enlarged when the
  // grid would have more than `max_cells` cells.
  PointGrid(double x_min, double y_min, double x_max, double y_max, double cell,
            std::size_t max_cells);

  void Insert(int index, const Point& p);
  double cell() const { return cell_; }
  // The ring that covers the whole grid from any cell.
  int MaxRing() const { return std::max(nx_, ny_); }

  // Calls fn(index) for every point in the cells at Chebyshev distance
  // exactly `ring` from p's cell. A point in ring r + 1 or beyond is at
  // least r · cell() from p in the plane.
  template <typename F>
  void ForEachInRing(const Point& p, int ring, F&& fn) const {
    const int cx = CellX(p.x), cy = CellY(p.y);
    for (int iy = cy - ring; iy <= cy + ring; ++iy) {
      if (iy < 0 || iy >= ny_) continue;
      const bool edge_row = iy == cy - ring || iy == cy + ring;
      for (int ix = cx - ring; ix <= cx + ring; ix += (edge_row || ring == 0) ? 1 : 2 * ring) {
        if (ix < 0 || ix >= nx_) continue;
        for (int j : cells_[static_cast<std::size_t>(iy) * nx_ + ix]) fn(j);
      }
    }
  }
  // Every point in the rings 0 … `rings`.
  template <typename F>
  void ForEachNear(const Point& p, int rings, F&& fn) const {
    for (int r = 0; r <= rings; ++r) ForEachInRing(p, r, fn);
  }
  // The rings that hold every point within planar distance `radius`.
  int RingsFor(double radius) const {
    const double r = std::ceil(radius / cell_);
    return r >= MaxRing() ? MaxRing() : static_cast<int>(r);
  }

 private:
  int CellX(double x) const;
  int CellY(double y) const;
  double x_min_, y_min_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

}  // namespace gig::mas::gen
