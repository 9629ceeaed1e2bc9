// Bridges and detours of a weighted graph, from one shortest-path spanning
// tree and its fundamental cycles: for every edge e, the length (Σ 1/w) of a
// path joining e's ends without e, or +∞ when e is a bridge. O(m log n).
// The exact attacker's disconnection rule uses them (disconnecting_cut.h).
#pragma once

#include <vector>

namespace gig::mas {

struct WeightedEdge {
  int a = 0, b = 0;
  double w = 0.0;  // > 0 and finite
};

struct LinkDetours {
  bool connected = false;      // whether every vertex is reachable (else detours is empty)
  std::vector<double> detour;  // per edge: a path's length between its ends avoiding it, +∞ for a bridge
  // λ₂(L) ≥ 1 / max_e S_e, S_e the sum of the tree distances d(u) to the root
  // over the robots u below tree edge e (docs/model.md §1b); 0 when disconnected.
  double lambda2_lower_bound = 0.0;
};

// The tree is rooted near the middle of a long shortest path (two sweeps),
// which keeps the sums S_e of the bound small. For a tree edge, the detour is its shortest covering fundamental cycle less
// the edge (every tree edge a non-tree edge covers is not a bridge, and the
// others are); for a non-tree edge, its tree path. Each is the length of an
// actual path, so it bounds the effective resistance between the edge's ends
// in the graph without it from above (Rayleigh monotonicity). Parallel edges
// and loops are allowed.
LinkDetours Detours(int n, const std::vector<WeightedEdge>& edges);

}  // namespace gig::mas
