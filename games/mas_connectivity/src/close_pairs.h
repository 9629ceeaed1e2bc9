// Pairs of robots near each other, found in about linear time (a grid in the
// plane), for checking start positions of networks of many robots and for
// counting an operator's minimum-distance rows; the double loop it replaces
// was quadratic (5·10⁹ pairs, 15 s, at 100,000 robots).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace gig::mas {

// The first pair (a, b), a < b, in the order of the double loop over a then
// b, whose 3-D distance is below min_distance(a, b) − 1e-12; none when there
// is none. `reach` must be at least every minimum distance. Robots are put in
// square cells of side at least `reach` in the (x, y) plane: only robots in
// the same or neighbouring cells can be closer than that.
std::optional<std::pair<int, int>> FirstTooClosePair(
    const Eigen::MatrixXd& positions, double reach,
    const std::function<double(int, int)>& min_distance);

// Calls visit(a, b) once for every pair with a in `from` (distinct robots)
// and b in the same or a neighbouring cell of side at least `reach`: every
// pair closer than `reach` in the plane, and some farther ones.
void ForEachPairNear(const Eigen::MatrixXd& positions, double reach, const std::vector<int>& from,
                     const std::function<void(int, int)>& visit);

}  // namespace gig::mas
