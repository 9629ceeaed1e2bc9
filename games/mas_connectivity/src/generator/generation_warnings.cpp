#include "generation_warnings.h"

#include <algorithm>
#include <deque>

#include "gig/mas/operator_program.h"

namespace gig::mas::gen {

bool FrozenUnderPaper(const std::vector<Point>& points, const std::vector<int>& controlled) {
  if (controlled.empty() || controlled.size() == points.size()) return false;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) x.row(static_cast<Eigen::Index>(i)) << points[i].x, points[i].y, points[i].z;
  return ReduceEdm(x, controlled).basis.cols() == 0;
}

namespace {

// The most unit flows (≤ limit + 1) from s to t, a cuttable link of capacity
// 1 each way and any other of capacity limit + 1; with the links of a
// minimum cut when the flow is at most `limit`.
struct Flow {
  int value = 0;
  std::vector<int> cut;
};

Flow MaxFlowUpTo(int n, const std::vector<Pair>& links, const std::vector<bool>& cuttable, int s, int t, int limit) {
  // Arc 2k: first → second, arc 2k + 1: second → first; residual capacities.
  const int big = limit + 1;
  std::vector<int> capacity(2 * links.size());
  std::vector<std::vector<int>> arcs_of(n);
  for (std::size_t k = 0; k < links.size(); ++k) {
    capacity[2 * k] = capacity[2 * k + 1] = cuttable[k] ? 1 : big;
    arcs_of[links[k].first].push_back(static_cast<int>(2 * k));
    arcs_of[links[k].second].push_back(static_cast<int>(2 * k + 1));
  }
  auto head = [&](int arc) { return arc % 2 == 0 ? links[arc / 2].second : links[arc / 2].first; };
  Flow flow;
  std::vector<int> via(n);
  while (flow.value <= limit) {
    std::fill(via.begin(), via.end(), -2);
    via[s] = -1;
    std::deque<int> queue{s};
    while (!queue.empty() && via[t] == -2) {
      const int u = queue.front();
      queue.pop_front();
      for (int arc : arcs_of[u])
        if (capacity[arc] > 0 && via[head(arc)] == -2) {
          via[head(arc)] = arc;
          queue.push_back(head(arc));
        }
    }
    if (via[t] == -2) {
      // The points reached from s: the links leaving them are a minimum cut.
      for (std::size_t k = 0; k < links.size(); ++k)
        if ((via[links[k].first] != -2) != (via[links[k].second] != -2)) flow.cut.push_back(static_cast<int>(k));
      return flow;
    }
    int bottleneck = big;
    for (int v = t; v != s; v = (via[v] % 2 == 0 ? links[via[v] / 2].first : links[via[v] / 2].second))
      bottleneck = std::min(bottleneck, capacity[via[v]]);
    for (int v = t; v != s; v = (via[v] % 2 == 0 ? links[via[v] / 2].first : links[via[v] / 2].second)) {
      capacity[via[v]] -= bottleneck;
      capacity[via[v] ^ 1] += bottleneck;
    }
    flow.value += bottleneck;
  }
  return flow;
}

}  // namespace

std::optional<std::vector<int>> DisconnectingCut(int num_points, const std::vector<Pair>& links,
                                                 const std::vector<bool>& cuttable, int budget, double max_work) {
  if (budget <= 0 || num_points < 2) return std::nullopt;
  if (budget == 1) {
    // A cuttable bridge (linear time, any size).
    const std::vector<Pair> bridges = Bridges(num_points, links);
    for (std::size_t k = 0; k < links.size(); ++k)
      if (cuttable[k] && std::binary_search(bridges.begin(), bridges.end(), links[k])) return std::vector<int>{static_cast<int>(k)};
    return std::nullopt;
  }
  if (static_cast<double>(num_points) * static_cast<double>(links.size() + num_points) * (budget + 1) > max_work)
    return std::nullopt;
  // A global minimum cut separates robot 0 from some robot t.
  for (int t = 1; t < num_points; ++t) {
    const Flow f = MaxFlowUpTo(num_points, links, cuttable, 0, t, budget);
    if (f.value <= budget) return f.cut;
  }
  return std::nullopt;
}

}  // namespace gig::mas::gen
