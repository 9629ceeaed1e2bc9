#include "spectral_bounds.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace gig::mas {

namespace {

// An orthonormal basis of 1⊥ in ℝⁿ: the last n − 1 columns of the Householder
// reflection that maps e₁ to 1/√n.
Eigen::MatrixXd OnesComplementBasis(int n) {
  Eigen::VectorXd h = Eigen::VectorXd::Constant(n, -1.0 / std::sqrt(double(n)));
  h(0) += 1.0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n) - (2.0 / h.squaredNorm()) * h * h.transpose();
  return H.rightCols(n - 1);
}

// σ Σᵢ cᵢ²/(μᵢ − t) for t < μ₁, cᵢ = q_i(a) − q_i(b).
double Secular(const ProjectedSpectrum& s, int a, int b, double sigma, double t) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < s.values.size(); ++i) {
    const double c = s.vectors(a, i) - s.vectors(b, i);
    sum += c * c / (s.values(i) - t);
  }
  return sigma * sum;
}

}  // namespace

ProjectedSpectrum SpectrumOnOnesComplement(const Eigen::MatrixXd& laplacian) {
  const int n = static_cast<int>(laplacian.rows());
  ProjectedSpectrum s;
  if (n < 2) return s;
  const Eigen::MatrixXd v = OnesComplementBasis(n);
  Eigen::MatrixXd m = v.transpose() * laplacian * v;
  m = 0.5 * (m + m.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  s.values = eig.eigenvalues();
  s.vectors = v * eig.eigenvectors();
  return s;
}

double DowndatedMinEigenvalue(const ProjectedSpectrum& s, int a, int b, double sigma,
                              double resolution) {
  const double mu1 = s.values(0);
  if (!(sigma > 0.0)) return mu1;
  // Below μ₁ the secular function is increasing from 0; at lo = μ₁ − σ‖c‖² it
  // is ≤ σ‖c‖²/(μ₁ − lo) = 1, so the root (or μ₁, when there is none) is in [lo, μ₁].
  double norm2 = 0.0;
  for (Eigen::Index i = 0; i < s.values.size(); ++i) {
    const double c = s.vectors(a, i) - s.vectors(b, i);
    norm2 += c * c;
  }
  double step = sigma * norm2 + resolution;
  double lo = mu1 - step;
  while (Secular(s, a, b, sigma, lo) > 1.0) {  // only by rounding
    step *= 2.0;
    lo = mu1 - step;
  }
  double hi = mu1;
  while (hi - lo > resolution) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (Secular(s, a, b, sigma, mid) <= 1.0)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

bool DowndatedMinEigenvalueAbove(const ProjectedSpectrum& s, int a, int b, double sigma,
                                 double theta) {
  if (!(theta < s.values(0))) return false;
  if (!(sigma > 0.0)) return true;
  return Secular(s, a, b, sigma, theta) < 1.0;
}

}  // namespace gig::mas
