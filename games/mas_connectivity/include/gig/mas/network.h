// Weights, Laplacian and algebraic connectivity of a configuration.
//   wᵢⱼ = f(‖xᵢ−xⱼ‖²), L = D − A, λ₂(L) the Fiedler value, u a Fiedler vector.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/mas/model.h"
#include "gig/mas/state.h"

namespace gig::mas {

// Squared distances and weights of every link of `model` at `positions`.
Eigen::VectorXd LinkSquaredDistances(const Model& model, const Eigen::MatrixXd& positions);
Eigen::VectorXd LinkWeights(const Model& model, const Eigen::MatrixXd& positions);

// The network a state leaves (the one function everybody uses for it: game,
// operators, attackers): links cut by realised jamming and the links of lost
// robots are removed (weight 0); λ₂ is that of the robots still there. The
// weights are the state's override when it has one (a leader's anticipated
// state, Player::AnticipatedState), else those of its positions. A link is
// protected (no attacker may cut it) when the model protects it or the state
// hardened it (MasState::hardened).
struct NetworkOf {
  Eigen::VectorXd weights;    // per model link, 0 when removed
  std::vector<bool> removed;  // per model link
  std::vector<int> alive;     // robots not lost, ascending
  std::vector<bool> is_protected;  // per model link (empty: the model's protected_links)
};
NetworkOf StateNetwork(const Model& model, const MasState& state);
Eigen::VectorXd LinkWeights(const Model& model, const MasState& state);
double Lambda2(const Model& model, const MasState& state);
// Per model link: protected by the model or hardened in `state`.
std::vector<bool> ProtectedLinks(const Model& model, const MasState& state);
// Of StateNetwork's result; by Lanczos for large sparse networks (sparse_spectrum.h).
double Lambda2(const Model& model, const NetworkOf& network);
// λ₂ of `network` without the links of `cut` (model link indices), of the
// robots still there: what an attacker's cut leaves the leader.
double Lambda2Without(const Model& model, NetworkOf network, const std::vector<int>& cut);

// Laplacian of n nodes from links and their weights; links flagged in
// `removed` (same length as links, may be empty) are left out.
Eigen::MatrixXd Laplacian(int n, const std::vector<Link>& links, const Eigen::VectorXd& weights,
                          const std::vector<bool>& removed = {});

struct Spectrum {
  double lambda2 = 0.0;     // second-smallest eigenvalue
  Eigen::VectorXd fiedler;  // a unit eigenvector of λ₂ (any one when repeated)
  // The eigenvalues within 1e-9 s of λ₂, s = max(1, 2 maxᵢ Lᵢᵢ) ≥ λ_max, and an
  // orthonormal basis of their eigenvectors (⊥ 1), n × multiplicity: when λ₂
  // is repeated, the Fiedler space, which unlike `fiedler` does not depend on
  // the solver.
  int multiplicity = 1;
  Eigen::MatrixXd fiedler_space;
};

// λ₂ of a symmetric Laplacian (dense, LAPACK dsyevd). Correct when λ₂ is repeated:
// eigenvalues are sorted, so the second one is λ₂ whatever its multiplicity.
double AlgebraicConnectivity(const Eigen::MatrixXd& laplacian);
Spectrum FiedlerSpectrum(const Eigen::MatrixXd& laplacian);
// λ₂ of the network of the robots `alive` only (the principal submatrix of
// the Laplacian): a lost robot is not an isolated vertex. The Fiedler vector
// is of full length, 0 at lost robots. All robots when `alive` lists them all.
double AlgebraicConnectivity(const Eigen::MatrixXd& laplacian, const std::vector<int>& alive);
Spectrum FiedlerSpectrum(const Eigen::MatrixXd& laplacian, const std::vector<int>& alive);

}  // namespace gig::mas
