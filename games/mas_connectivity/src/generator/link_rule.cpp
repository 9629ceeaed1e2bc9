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
  why = "expected complete, disk:R (a distance 0 < R ≤ 1e6) or knn:K (an integer 1 ≤ K ≤ " +
        std::to_string(kMaxK) + "), got '" + text + "'";
  LinkRule rule;
  if (text == "complete") return rule;
  auto tail = [&](const char* prefix) -> std::optional<std::string> {
    const std::string p(prefix);
    if (text.rfind(p, 0) != 0) return std::nullopt;
    return text.substr(p.size());
  };
  if (auto r = tail("disk:")) {
    double radius = 0;
    const auto [end, ec] = std::from_chars(r->data(), r->data() + r->size(), radius);
    if (ec != std::errc() || end != r->data() + r->size() || r->empty()) return std::nullopt;
    if (!std::isfinite(radius) || radius <= 0 || radius > kMaxRadius) return std::nullopt;
    rule.kind = LinkRule::Kind::kDisk;
    rule.radius = radius;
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
    case LinkRule::Kind::kDisk: out = DiskLinks(rule.radius, points, max_links); break;
    case LinkRule::Kind::kKnn: out = KnnLinks(rule.k, points); break;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.size() > max_links) return std::nullopt;
  return out;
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
  for (const auto& [a, b] : links) uf.Join(a, b);
  std::vector<int> size(n, 0);
  for (int i = 0; i < n; ++i) ++size[uf.Find(i)];
  // The largest component, ties to the one of the lowest robot.
  int root = uf.Find(0);
  for (int i = 0; i < n; ++i)
    if (size[uf.Find(i)] > size[root]) root = uf.Find(i);
  std::vector<int> outside;
  for (int i = 0; i < n; ++i)
    if (uf.Find(i) != root) outside.push_back(i);
  // For each robot outside: its nearest robot inside and that distance.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> partner(n, -1);
  auto offer = [&](int u, int v) {
    const double d = Distance(points[u], points[v]);
    if (d < dist[u] || (d == dist[u] && v < partner[u])) {
      dist[u] = d;
      partner[u] = v;
    }
  };
  for (int u : outside)
    for (int v = 0; v < n; ++v)
      if (uf.Find(v) == root) offer(u, v);
  std::vector<Pair> added;
  while (!outside.empty()) {
    // The shortest pair between the connected part and the rest.
    int u = outside[0];
    for (int w : outside)
      if (dist[w] < dist[u] || (dist[w] == dist[u] && w < u)) u = w;
    const Pair link{std::min(u, partner[u]), std::max(u, partner[u])};
    added.push_back(link);
    // u's whole component joins the connected part.
    const int joined = uf.Find(u);
    std::vector<int> moved, rest;
    for (int w : outside) (uf.Find(w) == joined ? moved : rest).push_back(w);
    for (int w : moved) uf.Join(w, root);
    root = uf.Find(root);
    for (int w : rest)
      for (int v : moved) offer(w, v);
    outside.swap(rest);
  }
  links.insert(links.end(), added.begin(), added.end());
  std::sort(links.begin(), links.end());
  return added;
}

}  // namespace gig::mas::gen
