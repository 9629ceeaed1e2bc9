#include "point_grid.h"

#include <algorithm>

namespace gig::mas::gen {

PointGrid::PointGrid(double x_min, double y_min, double x_max, double y_max, double cell,
                     std::size_t max_cells)
    : x_min_(x_min), y_min_(y_min), cell_(cell) {
  const double w = std::max(x_max - x_min, 0.0), h = std::max(y_max - y_min, 0.0);
  // Grow the cell until the grid is small enough (a tiny min distance in a
  // large box would otherwise ask for billions of cells).
  for (;;) {
    const double nx = std::floor(w / cell_) + 1, ny = std::floor(h / cell_) + 1;
    if (nx * ny <= static_cast<double>(std::max<std::size_t>(max_cells, 1))) {
      nx_ = static_cast<int>(nx);
      ny_ = static_cast<int>(ny);
      break;
    }
    cell_ *= 2;
  }
  cells_.resize(static_cast<std::size_t>(nx_) * ny_);
}

namespace {
// Clamped as a double first: a cast of a value beyond int is undefined.
int CellOf(double offset, double cell, int count) {
  return static_cast<int>(std::clamp(std::floor(offset / cell), 0.0, count - 1.0));
}
}  // namespace

int PointGrid::CellX(double x) const { return CellOf(x - x_min_, cell_, nx_); }
int PointGrid::CellY(double y) const { return CellOf(y - y_min_, cell_, ny_); }

void PointGrid::Insert(int index, const Point& p) {
  cells_[static_cast<std::size_t>(CellY(p.y)) * nx_ + CellX(p.x)].push_back(index);
}

}  // namespace gig::mas::gen
