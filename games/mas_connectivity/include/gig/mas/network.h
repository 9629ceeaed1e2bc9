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
// The weights a state stands for: its override when it has one, else those
// of its positions. Every attacker evaluates states through this.
Eigen::VectorXd StateLinkWeights(const Model& model, const MasState& state);

// Laplacian of n nodes from links and their weights; links flagged in
// `removed` (same length as links, may be empty) are left out.
Eigen::MatrixXd Laplacian(int n, const std::vector<Link>& links, const Eigen::VectorXd& weights,
                          const std::vector<bool>& removed = {});

struct Spectrum {
  double lambda2 = 0.0;     // second-smallest eigenvalue
  Eigen::VectorXd fiedler;  // a unit eigenvector of λ₂ (any one when repeated)
  int multiplicity = 1;     // of λ₂, to a relative tolerance
};

// λ₂ of a symmetric Laplacian (dense, Eigen). Correct when λ₂ is repeated:
// eigenvalues are sorted, so the second one is λ₂ whatever its multiplicity.
double AlgebraicConnectivity(const Eigen::MatrixXd& laplacian);
Spectrum FiedlerSpectrum(const Eigen::MatrixXd& laplacian);

}  // namespace gig::mas
