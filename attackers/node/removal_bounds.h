// Certified spectral facts about removing robots and links from a network,
// used by the exact searches to prune (derivations in docs/model.md,
// "Robot and cost attacks").
//
// A search node is a network G (what remains after a partial attack) with its
// Laplacian L and its spectrum on 1⊥ (μ₁ = λ₂ ≤ μ₂ ≤ …, eigenvectors qᵢ ⊥ 1).
// Removing robots R and links F (none at a robot of R) leaves
//   λ₂(G − R − F) = min { xᵀ(L − E)x : x ⊥ 1, x_R = 0, ‖x‖ = 1 },
//   E = Σ_u ω_u e_u e_uᵀ + Σ_{f∈F} w_f b_f b_fᵀ,
// ω_u the weight from robot u into R, b_f = e_a − e_b: removing a robot is
// removing its links and pinning its coordinate to 0. For t < μ₁,
// λ₂(G − R − F) > t exactly when the Schur complement
//   S(t) = Ω⁻¹ − UᵀZU + UᵀZC (CᵀZC)⁻¹ CᵀZU
// is positive definite, Z = (L − t)⁺ = Σᵢ qᵢqᵢᵀ/(μᵢ − t), U the columns of E
// (weights Ω), C = [e_r]_{r∈R} (Haynsworth inertia of the bordered matrix).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "attack_graph.h"
#include "spectral_bounds.h"

namespace gig::mas {

// What remains after `attack`, with its Laplacian, its spectrum on 1⊥ and
// per robot its neighbours (local indices) and link weights.
struct SearchNode {
  AttackSet attack;
  RemainingNetwork net;
  Eigen::MatrixXd laplacian;
  ProjectedSpectrum spectrum;
  std::vector<std::vector<std::pair<int, double>>> neighbours;
  int size() const { return static_cast<int>(net.robots.size()); }
  double lambda2() const { return size() < 2 ? 0.0 : spectrum.lambda2(); }
};
SearchNode MakeNode(const AttackGraph& g, AttackSet attack);
// max(1, 2 maxᵢ Lᵢᵢ) ≥ λ_max: the scale of the searches' numerical margins.
inline double MaxDegreeScale(const SearchNode& node) {
  return node.size() == 0 ? 1.0 : std::max(1.0, 2.0 * node.laplacian.diagonal().maxCoeff());
}

// Z = (L − t)⁺ on 1⊥ of a node, for t < μ₁: its entries on demand, from the
// whole matrix (`whole`: one n×n product, for many tests at one t) or from
// the eigenvectors' rows (O(n s²) per block of s robots).
class Resolvent {
 public:
  Resolvent(const SearchNode& node, double t, bool whole);
  double t() const { return t_; }
  // Z on the rows and columns `robots` (local indices).
  Eigen::MatrixXd Block(const std::vector<int>& robots) const;

 private:
  const SearchNode& node_;
  double t_;
  Eigen::VectorXd inverse_gap_;  // 1/(μᵢ − t)
  Eigen::MatrixXd whole_;        // empty unless asked for
};

// Whether λ₂(G − R − F) > z.t() is certain, R local robots and F local link
// indices of the node (net.links), no link of F at a robot of R; the weights
// of E are multiplied by `scale` (the concavity bound's r, else 1). False
// when z.t() is not below μ₁ by `margin`, or when the test is too close to
// call numerically.
bool CertainlyAbove(const SearchNode& node, const Resolvent& z, const std::vector<int>& robots,
                    const std::vector<int>& links, double margin, double scale = 1.0);

// The largest t (within `resolution`) at which CertainlyAbove(node, {robot},
// {}, scale) holds: a certified lower bound on the least eigenvalue of
// L − scale·E_robot over x ⊥ 1, x_robot = 0 (the concavity bound's term).
double RemovalLowerValue(const SearchNode& node, int robot, double scale, double margin,
                         double resolution);

// The Rayleigh quotient of L(G − R − F) at the node's Fiedler vector
// restricted to the robots left (centred): an upper bound on λ₂(G − R − F),
// +∞ when the restriction vanishes.
double RayleighAfter(const SearchNode& node, const std::vector<int>& robots,
                     const std::vector<int>& links);

}  // namespace gig::mas
