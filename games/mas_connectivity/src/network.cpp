#include "gig/mas/network.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace gig::mas {

Eigen::VectorXd LinkSquaredDistances(const Model& model, const Eigen::MatrixXd& positions) {
  const auto& links = model.links();
  Eigen::VectorXd d(links.size());
  for (size_t k = 0; k < links.size(); ++k)
    d(k) = (positions.row(links[k].i) - positions.row(links[k].j)).squaredNorm();
  return d;
}

Eigen::VectorXd LinkWeights(const Model& model, const Eigen::MatrixXd& positions) {
  Eigen::VectorXd d = LinkSquaredDistances(model, positions);
  for (Eigen::Index k = 0; k < d.size(); ++k) d(k) = model.weight().Value(d(k));
  return d;
}

Eigen::VectorXd StateLinkWeights(const Model& model, const MasState& state) {
  if (state.weights_override()) return *state.weights_override();
  return LinkWeights(model, state.positions());
}

Eigen::MatrixXd Laplacian(int n, const std::vector<Link>& links, const Eigen::VectorXd& weights,
                          const std::vector<bool>& removed) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < links.size(); ++k) {
    if (!removed.empty() && removed[k]) continue;
    const double w = weights(k);
    const int i = links[k].i, j = links[k].j;
    L(i, i) += w;
    L(j, j) += w;
    L(i, j) -= w;
    L(j, i) -= w;
  }
  return L;
}

double AlgebraicConnectivity(const Eigen::MatrixXd& laplacian) {
  if (laplacian.rows() < 2) return 0.0;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(laplacian, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

Spectrum FiedlerSpectrum(const Eigen::MatrixXd& laplacian) {
  Spectrum s;
  const auto n = laplacian.rows();
  if (n < 2) return s;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(laplacian);
  const Eigen::VectorXd& values = eig.eigenvalues();
  s.lambda2 = values(1);
  s.fiedler = eig.eigenvectors().col(1);
  const double tol = 1e-9 * std::max(1.0, std::abs(values(n - 1)));
  s.multiplicity = 0;
  for (Eigen::Index k = 1; k < n; ++k)
    if (std::abs(values(k) - s.lambda2) <= tol) ++s.multiplicity;
  return s;
}

}  // namespace gig::mas
