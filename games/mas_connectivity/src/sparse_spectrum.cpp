#include "gig/mas/sparse_spectrum.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <string>

#include "gig/error.h"

namespace gig::mas {

namespace {

// y = P (L + εI)⁻¹ P x with P = I − 11ᵀ/n: on 1⊥ the eigenvalues are
// 1/(μᵢ + ε) (μᵢ the Laplacian's there), and 1 goes to 0, so the largest are
// those of λ₂, λ₃, … whatever the number of components.
class DeflatedInverse {
 public:
  using Scalar = double;
  DeflatedInverse(const Eigen::SparseMatrix<double>& shifted) : n_(shifted.rows()) {
    ldlt_.compute(shifted);
    if (ldlt_.info() != Eigen::Success) throw Error("Lanczos: the sparse factorisation of L + εI failed");
  }
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y(y_out, n_);
    const Eigen::VectorXd px = x.array() - x.mean();
    y = ldlt_.solve(px);
    y.array() -= y.mean();
  }

 private:
  Eigen::Index n_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

}  // namespace

bool UseLanczos(int n, long links) {
  const double pairs = 0.5 * n * (n - 1.0);
  return n >= kLanczosMinRobots && links < kLanczosMaxDensity * pairs;
}

Spectrum LanczosFiedlerSpectrum(int n, const std::vector<Link>& links,
                                const Eigen::VectorXd& weights, const std::vector<bool>& removed) {
  // Too small for a Krylov space with room to spare: the dense solver.
  if (n < 16) return FiedlerSpectrum(Laplacian(n, links, weights, removed));
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < links.size(); ++k) {
    if (!removed.empty() && removed[k]) continue;
    const double w = weights(static_cast<Eigen::Index>(k));
    if (w == 0.0) continue;
    if (!std::isfinite(w)) throw Error("Lanczos: link weight " + std::to_string(w) + " is not finite");
    entries.emplace_back(links[k].i, links[k].j, -w);
    entries.emplace_back(links[k].j, links[k].i, -w);
    degree(links[k].i) += w;
    degree(links[k].j) += w;
  }
  // s ≥ λ_max (Gershgorin); ε = 1e-3 s keeps L + εI well conditioned while
  // 1/(μ + ε) still separates the small eigenvalues from the rest.
  const double scale = std::max(1.0, 2.0 * degree.maxCoeff());
  const double eps = 1e-3 * scale;
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, degree(i) + eps);
  Eigen::SparseMatrix<double> shifted(n, n);
  shifted.setFromTriplets(entries.begin(), entries.end());
  DeflatedInverse op(shifted);

  const double tol = 1e-9 * scale;  // λ₂'s multiplicity, as FiedlerSpectrum counts it
  for (int nev = std::min(4, n - 1);; nev = std::min(2 * nev, n - 1)) {
    const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
    Spectra::SymEigsSolver<DeflatedInverse> eigs(op, nev, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestAlge, 10000, 1e-13, Spectra::SortRule::LargestAlge);
    if (eigs.info() != Spectra::CompInfo::Successful)
      throw Error("Lanczos did not converge (λ₂ of " + std::to_string(n) + " robots)");
    const Eigen::VectorXd nu = eigs.eigenvalues();  // descending: λ ascending
    const Eigen::VectorXd lambda = (1.0 / nu.array()) - eps;
    int multiplicity = 0;
    while (multiplicity < nev && std::abs(lambda(multiplicity) - lambda(0)) <= tol) ++multiplicity;
    // Every computed value ties with λ₂: the Fiedler space may be larger.
    if (multiplicity == nev && nev < n - 1) continue;
    const Eigen::MatrixXd vectors = eigs.eigenvectors();
    Spectrum s;
    s.lambda2 = lambda(0);
    s.fiedler = vectors.col(0);
    s.multiplicity = multiplicity;
    s.fiedler_space = vectors.leftCols(multiplicity);
    return s;
  }
}

}  // namespace gig::mas
