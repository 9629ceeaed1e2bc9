#include "link_detours.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace gig::mas {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The edges at each vertex, compressed: vertex v's are at [start[v], start[v + 1]).
struct Adjacency {
  std::vector<int> start, other, edge;
  Adjacency(int n, const std::vector<WeightedEdge>& edges) : start(n + 1, 0) {
    for (const WeightedEdge& e : edges) {
      ++start[e.a + 1];
      ++start[e.b + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    other.resize(start[n]);
    edge.resize(start[n]);
    std::vector<int> at(start.begin(), start.end() - 1);
    for (int k = 0; k < static_cast<int>(edges.size()); ++k) {
      const WeightedEdge& e = edges[k];
      other[at[e.a]] = e.b;
      edge[at[e.a]++] = k;
      other[at[e.b]] = e.a;
      edge[at[e.b]++] = k;
    }
  }
};

// Shortest-path tree from vertex 0 (lengths 1/w): parent, parent edge, depth,
// distance, and the vertices in the order they were settled.
struct Tree {
  std::vector<int> parent, parent_edge, depth, order;
  std::vector<double> dist;
};

Tree ShortestPathTree(int n, const std::vector<WeightedEdge>& edges, const Adjacency& adj,
                      int root) {
  Tree t;
  t.parent.assign(n, -1);
  t.parent_edge.assign(n, -1);
  t.depth.assign(n, 0);
  t.dist.assign(n, kInf);
  std::vector<char> settled(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  t.dist[root] = 0.0;
  queue.emplace(0.0, root);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (settled[v]) continue;
    settled[v] = 1;
    t.order.push_back(v);
    if (t.parent[v] >= 0) t.depth[v] = t.depth[t.parent[v]] + 1;
    for (int p = adj.start[v]; p < adj.start[v + 1]; ++p) {
      const int u = adj.other[p];
      const double du = d + 1.0 / edges[adj.edge[p]].w;
      if (!settled[u] && du < t.dist[u]) {
        t.dist[u] = du;
        t.parent[u] = v;
        t.parent_edge[u] = adj.edge[p];
        queue.emplace(du, u);
      }
    }
  }
  return t;
}

// Lowest common ancestors by binary lifting.
class Ancestors {
 public:
  explicit Ancestors(const Tree& t) : depth_(t.depth) {
    const int n = static_cast<int>(t.parent.size());
    int levels = 1;
    while ((1 << levels) < n) ++levels;
    up_.assign(levels, std::vector<int>(n));
    for (int v = 0; v < n; ++v) up_[0][v] = t.parent[v] < 0 ? v : t.parent[v];
    for (int j = 1; j < levels; ++j)
      for (int v = 0; v < n; ++v) up_[j][v] = up_[j - 1][up_[j - 1][v]];
  }
  int Lca(int x, int y) const {
    if (depth_[x] < depth_[y]) std::swap(x, y);
    for (int j = static_cast<int>(up_.size()) - 1; j >= 0; --j)
      if (depth_[x] - (1 << j) >= depth_[y]) x = up_[j][x];
    if (x == y) return x;
    for (int j = static_cast<int>(up_.size()) - 1; j >= 0; --j)
      if (up_[j][x] != up_[j][y]) {
        x = up_[j][x];
        y = up_[j][y];
      }
    return up_[0][x];
  }

 private:
  const std::vector<int>& depth_;
  std::vector<std::vector<int>> up_;
};

}  // namespace

LinkDetours Detours(int n, const std::vector<WeightedEdge>& edges) {
  LinkDetours out;
  if (n <= 0) return out;
  const Adjacency adj(n, edges);
  const Tree first = ShortestPathTree(n, edges, adj, 0);
  if (static_cast<int>(first.order.size()) < n) return out;  // disconnected
  out.connected = true;
  // Root: halfway along a shortest path between a robot farthest from robot 0
  // and one farthest from that robot.
  const Tree sweep = ShortestPathTree(n, edges, adj, first.order.back());
  int root = sweep.order.back();
  while (sweep.parent[root] >= 0 && sweep.dist[root] > 0.5 * sweep.dist[sweep.order.back()])
    root = sweep.parent[root];
  const Tree tree = ShortestPathTree(n, edges, adj, root);
  // S_e for the edge above each robot: its own distance plus its children's
  // sums (children are settled after their parents).
  std::vector<double> below(tree.dist);
  double largest = 0.0;
  for (auto it = tree.order.rbegin(); it != tree.order.rend(); ++it) {
    if (tree.parent[*it] < 0) continue;
    largest = std::max(largest, below[*it]);
    below[tree.parent[*it]] += below[*it];
  }
  out.lambda2_lower_bound = largest > 0.0 ? 1.0 / largest : 0.0;
  const int m = static_cast<int>(edges.size());
  out.detour.assign(m, kInf);
  std::vector<char> in_tree(m, 0);
  for (int v = 0; v < n; ++v)
    if (tree.parent_edge[v] >= 0) in_tree[tree.parent_edge[v]] = 1;
  // Non-tree edges f = (x, y): the fundamental cycle's length C_f, and the
  // tree path x … y as f's own detour.
  const Ancestors anc(tree);
  struct Cycle {
    double length;
    int edge, lca;
  };
  std::vector<Cycle> cycles;
  for (int k = 0; k < m; ++k) {
    if (in_tree[k]) continue;
    const WeightedEdge& e = edges[k];
    const int l = anc.Lca(e.a, e.b);
    const double path = (tree.dist[e.a] - tree.dist[l]) + (tree.dist[e.b] - tree.dist[l]);
    out.detour[k] = path;
    cycles.push_back({path + 1.0 / e.w, k, l});
  }
  // Shortest cycles first: each tree edge takes the first cycle through it.
  // jump[v] leads from v to the nearest ancestor-or-self whose tree edge
  // (v, parent v) no cycle has covered yet (path-compressed).
  std::sort(cycles.begin(), cycles.end(), [](const Cycle& x, const Cycle& y) {
    return x.length < y.length || (x.length == y.length && x.edge < y.edge);
  });
  std::vector<int> jump(n);
  std::iota(jump.begin(), jump.end(), 0);
  auto find = [&](int v) {
    int root = v;
    while (jump[root] != root) root = jump[root];
    while (jump[v] != root) v = std::exchange(jump[v], root);
    return root;
  };
  for (const Cycle& c : cycles) {
    for (int end : {edges[c.edge].a, edges[c.edge].b}) {
      for (int v = find(end); tree.depth[v] > tree.depth[c.lca]; v = find(v)) {
        const int te = tree.parent_edge[v];
        out.detour[te] = c.length - 1.0 / edges[te].w;
        jump[v] = tree.parent[v];
      }
    }
  }
  return out;
}

}  // namespace gig::mas
