// The exact attack when the budget can disconnect the network (docs/model.md
// §1b). A cut whose removal leaves the network disconnected has λ₂ = 0, the
// least value any cut can have, so the attacker's cut is the
// lexicographically first ψ-subset that disconnects, unless a subset before it
// has λ₂ within the tie tolerance of 0. Both are decided combinatorially (a
// spanning tree, its fundamental cycles and one sparse LDLᵀ), without a dense
// spectrum: O(m log n) against the O(n³) eigen-solve of the search.
#pragma once

#include <optional>
#include <vector>

#include "cut_search.h"
#include "link_detours.h"

namespace gig::mas {

// Whether every weight is finite and ≥ 0, i.e. L is a graph Laplacian whose
// links of positive weight decide connectivity. (A leader's linearised
// weights can be negative; then nothing here applies.)
bool IsGraphLaplacian(const CutGraph& g);

// Whether the links of positive weight, less those in `cut`, leave some robot
// unreachable from another (union-find, O(m)).
bool Disconnects(const CutGraph& g, const std::vector<int>& cut);

// Whether λ₂ > t (t > 0) for the Laplacian of these edges, by the inertia
// of a sparse LDLᵀ factorisation of L − tI (exactly one negative pivot).
bool Lambda2Above(int n, const std::vector<WeightedEdge>& edges, double t);

struct DisconnectingCut {
  std::vector<int> links;      // ascending link indices
  long subsets_bounded = 0;    // k-subsets before it, shown to have λ₂ > tolerance
};

// With P the first k − 1 candidates and H = G − P: the lexicographically
// first k-subset of the candidates that disconnects G, i.e. the first k
// candidates when H is disconnected, else P ∪ {c}, c the first later
// candidate that is a bridge of H, when every k-subset before it (P ∪ {c'},
// c' a candidate before c) is shown to have λ₂ > tolerance by
//
//   λ₂(H − e) ≥ λ₂(H) / (1 + w_e ℓ_e),  ℓ_e the length (Σ 1/w) of a path
//                                         joining e's ends in H − e,
//
// and λ₂(H) > tolerance · (1 + max w_e ℓ_e), by the inertia of a sparse LDLᵀ
// of L_H − tI. nullopt when neither holds: no such c, or a bound too weak (the
// caller then searches). Requires IsGraphLaplacian(g) and 1 ≤ k ≤ |candidates|.
std::optional<DisconnectingCut> FirstDisconnectingCut(const CutGraph& g, int k, double tolerance);

}  // namespace gig::mas
