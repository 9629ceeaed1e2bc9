// Models and independent reference computations for the MAS unit tests.
// Everything here is written from the paper / DESIGN.md §1, not from gig's
// implementation: own Laplacian, own λ₂, own BFS, own weight formula.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../../../games/mas_connectivity/src/exponential_decay.h"
#include "gig/mas/model.h"

namespace gig::mas::testing {

// The paper's weight, written out: f(d) = δ^((c₁ − d)/(c₁ − c₂)), no cap, no cut-off.
struct PaperWeight {
  double delta = 0.1, c1 = 2.0, c2 = 6.0;
  double Value(double d) const { return std::pow(delta, (c1 - d) / (c1 - c2)); }
  // d/dd δ^((c₁−d)/(c₁−c₂)) = f(d) · ln δ · (−1/(c₁ − c₂)).
  double Derivative(double d) const { return Value(d) * std::log(delta) / (c2 - c1); }
};

// Case 1 of the paper (examples/paper/case1.yaml): uav 0,1 at altitude 1.2;
// ugv 2..7 at altitude 0; UGV links 1-2,1-3,2-3,4-5,4-6,5-6,3-4 (1-based in
// the layer), uav.1–uav.2 linked, every UAV–UGV pair linked, ugv3–ugv4 protected.
inline std::shared_ptr<const Model> MakeCase1Model() {
  std::vector<Layer> layers(2);
  layers[0] = Layer{"uav", 1.2, 1.0, {0, 1}};
  layers[1] = Layer{"ugv", 0.0, 1.0, {2, 3, 4, 5, 6, 7}};
  std::vector<std::string> ids = {"uav.1", "uav.2", "ugv.1", "ugv.2",
                                  "ugv.3", "ugv.4", "ugv.5", "ugv.6"};
  Eigen::MatrixXd x(8, 3);
  x << 3, 1, 1.2,  //
      3, 2, 1.2,   //
      0, 0, 0,     //
      0, 1.5, 0,   //
      1, 0, 0,     //
      2, 0, 0,     //
      3, -1.5, 0,  //
      3, 0, 0;
  std::vector<Link> links;
  links.push_back({0, 1, LinkKind::kInLayer, false});
  const int ugv_pairs[7][2] = {{1, 2}, {1, 3}, {2, 3}, {4, 5}, {4, 6}, {5, 6}, {3, 4}};
  for (const auto& p : ugv_pairs) {
    const int a = 1 + p[0], b = 1 + p[1];  // ugv.k is global index k + 1
    links.push_back({a, b, LinkKind::kInLayer, p[0] == 3 && p[1] == 4});
  }
  for (int u = 0; u < 2; ++u)
    for (int g = 2; g < 8; ++g) links.push_back({u, g, LinkKind::kCrossLayer, false});
  auto weight = std::make_shared<ExponentialDecay>(0.1, 2.0, 6.0, false, false);
  return std::make_shared<Model>(layers, ids, x, links, 1.2, weight);
}

// A random two-layer model: `n_top` robots at altitude 1, `n_bottom` at 0,
// positions uniform in [0, span]², each possible link present with
// probability p (plus a spanning path so the graph is connected), a few
// in-layer links protected. Weight: the paper's, optionally cut off.
inline std::shared_ptr<const Model> MakeRandomModel(std::mt19937& rng, int n_top, int n_bottom,
                                                    double p, double span = 2.5,
                                                    bool cutoff = false) {
  std::uniform_real_distribution<double> coord(0.0, span);
  std::bernoulli_distribution has_link(p), is_protected(0.15);
  const int n = n_top + n_bottom;
  std::vector<Layer> layers(2);
  layers[0] = Layer{"top", 1.0, 0.1, {}};
  layers[1] = Layer{"bottom", 0.0, 0.1, {}};
  std::vector<std::string> ids;
  Eigen::MatrixXd x(n, 3);
  for (int r = 0; r < n; ++r) {
    const int l = r < n_top ? 0 : 1;
    layers[l].robots.push_back(r);
    ids.push_back(layers[l].name + "." + std::to_string(layers[l].robots.size()));
    x.row(r) << coord(rng), coord(rng), layers[l].altitude;
  }
  auto layer_of = [&](int r) { return r < n_top ? 0 : 1; };
  std::vector<Link> links;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!(j == i + 1 || has_link(rng))) continue;
      const bool same = layer_of(i) == layer_of(j);
      links.push_back({i, j, same ? LinkKind::kInLayer : LinkKind::kCrossLayer,
                       same && is_protected(rng)});
    }
  auto weight = std::make_shared<ExponentialDecay>(0.1, 2.0, 6.0, false, cutoff);
  return std::make_shared<Model>(layers, ids, x, links, 0.1, weight);
}

// Dense Laplacian written from the definition L = D − A.
inline Eigen::MatrixXd RefLaplacian(int n, const std::vector<std::pair<int, int>>& edges,
                                    const std::vector<double>& w) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < edges.size(); ++k) {
    a(edges[k].first, edges[k].second) += w[k];
    a(edges[k].second, edges[k].first) += w[k];
  }
  Eigen::MatrixXd d = a.rowwise().sum().asDiagonal();
  return d - a;
}

// Second-smallest eigenvalue of a symmetric matrix.
inline double RefLambda2(const Eigen::MatrixXd& l) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(l, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

inline double MinEigenvalue(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m + m.transpose()),
                                                     Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0);
}

// Number of connected components by breadth-first search.
inline int RefComponents(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<std::vector<int>> adj(n);
  for (const auto& [a, b] : edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::vector<bool> seen(n, false);
  int count = 0;
  for (int s = 0; s < n; ++s) {
    if (seen[s]) continue;
    ++count;
    std::queue<int> q;
    q.push(s);
    seen[s] = true;
    while (!q.empty()) {
      const int v = q.front();
      q.pop();
      for (int u : adj[v])
        if (!seen[u]) {
          seen[u] = true;
          q.push(u);
        }
    }
  }
  return count;
}

inline std::vector<std::pair<int, int>> EdgesOf(const std::vector<Link>& links) {
  std::vector<std::pair<int, int>> e;
  for (const auto& l : links) e.emplace_back(l.i, l.j);
  return e;
}

// Unit-weight links of a graph given as pairs.
inline std::vector<Link> LinksOf(const std::vector<std::pair<int, int>>& edges) {
  std::vector<Link> links;
  for (const auto& [a, b] : edges) links.push_back({std::min(a, b), std::max(a, b)});
  return links;
}

inline long Binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  long r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace gig::mas::testing
