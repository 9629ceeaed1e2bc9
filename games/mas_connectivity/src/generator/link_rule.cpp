#include "link_rule.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>

namespace gig::mas::gen {

namespace {

constexpr double kMaxRadius = 1e6;
constexpr int kMaxK = 10000;

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int Find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  bool Join(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

struct Bounds {
  double x_min, y_min, x_max, y_max;
};

Bounds BoundsOf(const std::vector<Point>& points) {
  Bounds b{points[0].x, points[0].y, points[0].x, points[0].y};
  for (const Point& p : points) {
    b.x_min = std::min(b.x_min, p.x);
    b.y_min = std::min(b.y_min, p.y);
    b.x_max = std::max(b.x_max, p.x);
    b.y_max = std::max(b.y_max, p.y);
  }
  return b;
}

// A grid of every point with about one point per cell (at least `cell`).
PointGrid GridOf(const std::vector<Point>& points, double cell) {
  const Bounds b = BoundsOf(points);
  const double area = std::max((b.x_max - b.x_min) * (b.y_max - b.y_min), 1e-12);
  const double side = std::sqrt(area / static_cast<double>(points.size()));
  PointGrid grid(b.x_min, b.y_min, b.x_max, b.y_max, std::max({cell, side, 1e-9}),
                 4 * points.size() + 16);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) grid.Insert(i, points[i]);
  return grid;
}

std::vector<Pair> DiskLinks(double radius, const std::vector<Point>& points, std::size_t max_links) {
  const PointGrid grid = GridOf(points, radius);
  const int rings = grid.RingsFor(radius);
  std::vector<Pair> out;
  for (int i = 0; i < static_cast<int>(points.size()) && out.size() <= max_links; ++i)
    grid.ForEachNear(points[i], rings, [&](int j) {
      if (j > i && Distance(points[i], points[j]) <= radius) out.emplace_back(i, j);
    });
  return out;
}

// The k nearest of point i, ties to the lower index: rings of the grid until
// the k-th best is nearer than anything unseen.
std::vector<int> Nearest(const PointGrid& grid, const std::vector<Point>& points, int i, int k) {
  using Candidate = std::pair<double, int>;
  std::vector<Candidate> best;
  for (int ring = 0; ring <= grid.MaxRing(); ++ring) {
    grid.ForEachInRing(points[i], ring, [&](int j) {
      if (j != i) best.emplace_back(Distance(points[i], points[j]), j);
    });
    if (static_cast<int>(best.size()) >= k) {
      std::nth_element(best.begin(), best.begin() + (k - 1), best.end());
      // Unseen points are at least ring · cell away; equal distances could
      // still tie with a lower index, so only a strictly nearer k-th stops.
      if (best[k - 1].first < ring * grid.cell()) break;
    }
  }
  std::sort(best.begin(), best.end());
  best.resize(std::min<std::size_t>(best.size(), static_cast<std::size_t>(k)));
  std::vector<int> out;
  for (const Candidate& c : best) out.push_back(c.second);
  return out;
}

std::vector<Pair> KnnLinks(int k, const std::vector<Point>& points) {
  const PointGrid grid = GridOf(points, 0.0);
  std::vector<Pair> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    for (int j : Nearest(grid, points, i, k)) out.emplace_back(std::min(i, j), std::max(i, j));
  return out;
}

}  // namespace

std::optional<LinkRule> ParseLinkRule(const std::string& text, std::string& why) {
  why = "expected complete, disk:R (a distance 0 < R ≤ 1e6), knn:K (an integer 1 ≤ K ≤ " +
        std::to_string(kMaxK) + ") or degree:K (an expected number of neighbours 0 < K ≤ " +
        std::to_string(kMaxK) + "), got '" + text + "'";
  LinkRule rule;
  if (text == "complete") return rule;
  auto tail = [&](const char* prefix) -> std::optional<std::string> {
    const std::string p(prefix);
    if (text.rfind(p, 0) != 0) return std::nullopt;
    return text.substr(p.size());
  };
  // The whole tail as a finite number in (0, most], or nothing.
  auto positive = [](const std::string& t, double most) -> std::optional<double> {
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || t.empty()) return std::nullopt;
    if (!std::isfinite(v) || v <= 0 || v > most) return std::nullopt;
    return v;
  };
  if (auto r = tail("disk:")) {
    const auto radius = positive(*r, kMaxRadius);
    if (!radius) return std::nullopt;
    rule.kind = LinkRule::Kind::kDisk;
    rule.radius = *radius;
    return rule;
  }
  if (auto r = tail("degree:")) {
    const auto k = positive(*r, kMaxK);
    if (!k) return std::nullopt;
    rule.kind = LinkRule::Kind::kDegree;
    rule.degree = *k;
    return rule;
  }
  if (auto r = tail("knn:")) {
    int k = 0;
    const auto [end, ec] = std::from_chars(r->data(), r->data() + r->size(), k);
    if (ec != std::errc() || end != r->data() + r->size() || r->empty()) return std::nullopt;
    if (k < 1 || k > kMaxK) return std::nullopt;
    rule.kind = LinkRule::Kind::kKnn;
    rule.k = k;
    return rule;
  }
  return std::nullopt;
}

std::optional<std::vector<Pair>> RuleLinks(const LinkRule& rule, const std::vector<Point>& points,
                                           std::size_t max_links) {
  std::vector<Pair> out;
  const int n = static_cast<int>(points.size());
  switch (rule.kind) {
    case LinkRule::Kind::kComplete: {
      if (static_cast<std::size_t>(n) * (n - 1) / 2 > max_links) return std::nullopt;
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) out.emplace_back(i, j);
      return out;
    }
    case LinkRule::Kind::kDisk:
    case LinkRule::Kind::kDegree: out = DiskLinks(rule.radius, points, max_links); break;
    case LinkRule::Kind::kKnn:
      // At least n · K / 2 pairs: refuse before drawing them.
      if (static_cast<std::size_t>(n) * rule.k / 2 > max_links) return std::nullopt;
      out = KnnLinks(rule.k, points);
      break;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.size() > max_links) return std::nullopt;
  return out;
}

namespace {

// Tarjan's bridge search, iterative (networks of 10⁵ robots would overflow
// a recursive one): the 2-edge-connected component of every point, and the
// bridges.
struct BridgeSearch {
  std::vector<int> component;
  std::vector<Pair> bridges;
};

BridgeSearch SearchBridges(int n, const std::vector<Pair>& links) {
  std::vector<std::vector<std::pair<int, int>>> adjacent(n);  // (neighbour, link)
  for (int k = 0; k < static_cast<int>(links.size()); ++k) {
    adjacent[links[k].first].emplace_back(links[k].second, k);
    adjacent[links[k].second].emplace_back(links[k].first, k);
  }
  std::vector<int> order(n, -1), low(n, 0);
  std::vector<bool> is_bridge(links.size(), false);
  int next = 0;
  struct Frame {
    int point, via, edge;  // via: the link it was reached by; edge: next adjacency to scan
  };
  for (int root = 0; root < n; ++root) {
    if (order[root] >= 0) continue;
    std::vector<Frame> stack{{root, -1, 0}};
    order[root] = low[root] = next++;
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.edge < static_cast<int>(adjacent[f.point].size())) {
        const auto [v, k] = adjacent[f.point][f.edge++];
        if (k == f.via) continue;
        if (order[v] < 0) {
          order[v] = low[v] = next++;
          stack.push_back({v, k, 0});
        } else {
          low[f.point] = std::min(low[f.point], order[v]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (!stack.empty()) {
        low[stack.back().point] = std::min(low[stack.back().point], low[done.point]);
        if (low[done.point] > order[stack.back().point]) is_bridge[done.via] = true;
      }
    }
  }
  BridgeSearch out;
  UnionFind uf(n);
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (is_bridge[k]) out.bridges.push_back(links[k]);
    else uf.Join(links[k].first, links[k].second);
  }
  out.component.resize(n);
  for (int i = 0; i < n; ++i) out.component[i] = uf.Find(i);
  return out;
}

}  // namespace

std::vector<Pair> Bridges(int num_points, const std::vector<Pair>& links) {
  std::vector<Pair> bridges = SearchBridges(num_points, links).bridges;
  std::sort(bridges.begin(), bridges.end());
  return bridges;
}

std::vector<Pair> TwoEdgeConnect(const std::vector<Point>& points, std::vector<Pair>& links) {
  const int n = static_cast<int>(points.size());
  BridgeSearch search = SearchBridges(n, links);
  std::vector<Pair> added;
  if (search.bridges.empty()) return added;
  std::vector<Pair> sorted = links;
  std::sort(sorted.begin(), sorted.end());
  struct Candidate {
    double d;
    Pair pair;
    bool operator<(const Candidate& o) const { return d < o.d || (d == o.d && pair < o.pair); }
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (!std::binary_search(sorted.begin(), sorted.end(), Pair{i, j}))
        candidates.push_back({Distance(points[i], points[j]), Pair{i, j}});
  std::sort(candidates.begin(), candidates.end());
  for (const Candidate& c : candidates) {
    if (search.component[c.pair.first] == search.component[c.pair.second]) continue;
    links.push_back(c.pair);
    added.push_back(c.pair);
    search = SearchBridges(n, links);
    if (search.bridges.empty()) break;
  }
  std::sort(links.begin(), links.end());
  return added;
}

int Components(int num_points, const std::vector<Pair>& links) {
  UnionFind uf(num_points);
  int components = num_points;
  for (const auto& [a, b] : links)
    if (uf.Join(a, b)) --components;
  return components;
}

std::vector<Pair> Connect(const std::vector<Point>& points, std::vector<Pair>& links) {
  const int n = static_cast<int>(points.size());
  UnionFind uf(n);
  int components = n;
  for (const auto& [a, b] : links)
    if (uf.Join(a, b)) --components;
  if (components == 1) return {};
  const PointGrid grid = GridOf(points, 0.0);
  // Pairs are ordered by (distance, robots), so that ties cannot make a cycle.
  struct Candidate {
    double d = std::numeric_limits<double>::infinity();
    Pair pair{-1, -1};
    bool operator<(const Candidate& o) const { return d < o.d || (d == o.d && pair < o.pair); }
  };
  std::vector<Pair> added;
  std::vector<int> comp(n);
  while (components > 1) {
    // Borůvka: every component finds its nearest robot of another component.
    for (int i = 0; i < n; ++i) comp[i] = uf.Find(i);
    std::vector<Candidate> best(n);
    auto scan = [&](int u, int ring) {
      grid.ForEachInRing(points[u], ring, [&](int v) {
        if (comp[v] == comp[u]) return;
        const Candidate c{Distance(points[u], points[v]), Pair{std::min(u, v), std::max(u, v)}};
        if (c < best[comp[u]]) best[comp[u]] = c;
      });
    };
    // Neighbouring cells first, so that the bound below prunes early.
    for (int u = 0; u < n; ++u)
      for (int ring = 0; ring <= 1; ++ring) scan(u, ring);
    for (int u = 0; u < n; ++u)
      for (int ring = 2; ring <= grid.MaxRing(); ++ring) {
        // A robot in ring r is at least (r − 1) · cell away.
        if ((ring - 1) * grid.cell() > best[comp[u]].d) break;
        scan(u, ring);
      }
    for (int c = 0; c < n; ++c) {
      if (best[c].pair.first < 0) continue;
      if (uf.Join(best[c].pair.first, best[c].pair.second)) {
        added.push_back(best[c].pair);
        --components;
      }
    }
  }
  links.insert(links.end(), added.begin(), added.end());
  std::sort(links.begin(), links.end());
  return added;
}

}  // namespace gig::mas::gen
