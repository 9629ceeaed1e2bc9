#include "disconnecting_cut.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "link_detours.h"

namespace gig::mas {

namespace {

// The links of positive weight, less those in `cut` (ascending), as edges;
// edge_of[k] is link k's edge, −1 when it is not one.
std::vector<WeightedEdge> EdgesWithout(const CutGraph& g, const std::vector<int>& cut,
                                       std::vector<int>* edge_of = nullptr) {
  const int m = static_cast<int>(g.links->size());
  std::vector<WeightedEdge> edges;
  if (edge_of) edge_of->assign(m, -1);
  for (int k = 0; k < m; ++k) {
    const double w = g.weights(k);
    if (!(w > 0.0) || std::binary_search(cut.begin(), cut.end(), k)) continue;
    if (edge_of) (*edge_of)[k] = static_cast<int>(edges.size());
    edges.push_back({(*g.links)[k].i, (*g.links)[k].j, w});
  }
  return edges;
}

}  // namespace

// Sylvester's law of inertia: L − tI has as many negative pivots in its LDLᵀ
// factorisation as eigenvalues below t, and one of them is 0 (the ones
// vector), so λ₂ > t iff exactly one pivot is negative and none is 0.
bool Lambda2Above(int n, const std::vector<WeightedEdge>& edges, double t) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(2 * edges.size() + static_cast<size_t>(n));
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(n);
  for (const WeightedEdge& e : edges) {
    if (e.a == e.b) continue;  // a loop adds nothing to L
    entries.emplace_back(e.a, e.b, -e.w);
    entries.emplace_back(e.b, e.a, -e.w);
    degree(e.a) += e.w;
    degree(e.b) += e.w;
  }
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, degree(i) - t);
  Eigen::SparseMatrix<double> shifted(n, n);
  shifted.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(shifted);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd d = ldlt.vectorD();
  if (!d.allFinite() || (d.array() == 0.0).any()) return false;
  return (d.array() < 0.0).count() == 1;
}

bool IsGraphLaplacian(const CutGraph& g) {
  return g.weights.allFinite() && (g.weights.array() >= 0.0).all();
}

bool Disconnects(const CutGraph& g, const std::vector<int>& cut) {
  std::vector<int> sorted = cut;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> root(g.num_robots);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  int components = g.num_robots;
  for (const WeightedEdge& e : EdgesWithout(g, sorted)) {
    const int x = find(e.a), y = find(e.b);
    if (x != y) {
      root[x] = y;
      --components;
    }
  }
  return components > 1;
}

std::optional<DisconnectingCut> FirstDisconnectingCut(const CutGraph& g, int k, double tolerance) {
  const std::vector<int> prefix(g.candidates.begin(), g.candidates.begin() + (k - 1));
  std::vector<int> edge_of;
  const std::vector<WeightedEdge> h = EdgesWithout(g, prefix, &edge_of);
  const LinkDetours detours = Detours(g.num_robots, h);
  DisconnectingCut out;
  if (!detours.connected) {  // the prefix (or nothing) already disconnects
    out.links.assign(g.candidates.begin(), g.candidates.begin() + k);
    return out;
  }
  // The first later candidate that is a bridge of H, and the worst ratio
  // w_e ℓ_e of the candidates before it.
  double worst = 0.0;
  const int m = static_cast<int>(g.candidates.size());
  for (int j = k - 1; j < m; ++j) {
    const int link = g.candidates[j];
    const int e = edge_of[link];
    if (e >= 0 && std::isinf(detours.detour[e])) {
      out.links = prefix;
      out.links.push_back(link);
      std::sort(out.links.begin(), out.links.end());
      // λ₂(H) > t by the tree's bound, or else by the inertia of L_H − tI.
      const double t = tolerance * (1.0 + worst);
      if (out.subsets_bounded > 0 && !(detours.lambda2_lower_bound > t) &&
          !Lambda2Above(g.num_robots, h, t))
        return std::nullopt;
      return out;
    }
    if (e >= 0) worst = std::max(worst, h[e].w * detours.detour[e]);  // weight 0: cutting changes nothing
    ++out.subsets_bounded;
  }
  return std::nullopt;
}

}  // namespace gig::mas
