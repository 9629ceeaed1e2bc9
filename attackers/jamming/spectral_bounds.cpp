#include "spectral_bounds.h"

#include <algorithm>
#include <cmath>

#include "gig/mas/symmetric_eigen.h"

namespace gig::mas {

namespace {

// φ(t) = σ Σᵢ cᵢ²/(μᵢ − t) and φ′(t) = σ Σᵢ cᵢ²/(μᵢ − t)², for t < μ₁.
struct SecularAt {
  double phi, slope;
};
SecularAt Secular(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2, double sigma, double t) {
  double phi = 0.0, slope = 0.0;
  const Eigen::Index m = mu.size();
  for (Eigen::Index i = 0; i < m; ++i) {
    const double d = 1.0 / (mu(i) - t);
    const double term = c2(i) * d;
    phi += term;
    slope += term * d;
  }
  return {sigma * phi, sigma * slope};
}

}  // namespace

namespace {

// H = I − τhhᵀ, h = e₁ − 1/√n, maps e₁ to 1/√n; V = H's last n − 1 columns.
struct OnesReflection {
  Eigen::VectorXd h;
  double tau = 0.0;
  explicit OnesReflection(int n) : h(Eigen::VectorXd::Constant(n, -1.0 / std::sqrt(double(n)))) {
    h(0) += 1.0;
    tau = 2.0 / h.squaredNorm();
  }
  // VᵀLV, lower triangle only (all the solvers read): HLH = L − hvᵀ − vhᵀ
  // with p = Lh, v = τp − (τ²/2)(hᵀp)h, and VᵀLV its trailing block.
  Eigen::MatrixXd Project(const Eigen::MatrixXd& laplacian) const {
    const int n = static_cast<int>(laplacian.rows());
    const Eigen::VectorXd p = laplacian * h;
    const Eigen::VectorXd v = tau * p - (0.5 * tau * tau * h.dot(p)) * h;
    Eigen::MatrixXd m(n - 1, n - 1);
    for (int j = 1; j < n; ++j)
      for (int i = j; i < n; ++i) m(i - 1, j - 1) = laplacian(i, j) - h(i) * v(j) - v(i) * h(j);
    return m;
  }
  // Q = VY = Ỹ − τh(h₂:ₙᵀY), Ỹ = Y with a zero row on top.
  Eigen::MatrixXd Lift(const Eigen::MatrixXd& y) const {
    const Eigen::Index n = h.size();
    const Eigen::RowVectorXd hy = tau * (h.tail(n - 1).transpose() * y);
    Eigen::MatrixXd q(n, y.cols());
    q.row(0) = -h(0) * hy;
    q.bottomRows(n - 1) = y - h.tail(n - 1) * hy;
    return q;
  }
};

}  // namespace

ProjectedSpectrum SpectrumOnOnesComplement(const Eigen::MatrixXd& laplacian) {
  const int n = static_cast<int>(laplacian.rows());
  ProjectedSpectrum s;
  if (n < 2) return s;
  const OnesReflection reflection(n);
  Eigen::MatrixXd m = reflection.Project(laplacian);
  Eigen::VectorXd values;
  SymmetricEigenpairs(m, values);  // m now holds the eigenvectors Y
  s.vectors = reflection.Lift(m);
  s.values = std::move(values);
  s.by_robot = s.vectors.transpose();
  return s;
}

ProjectedSpectrum LowestOnOnesComplement(const Eigen::MatrixXd& laplacian, int count) {
  const int n = static_cast<int>(laplacian.rows());
  ProjectedSpectrum s;
  if (n < 2) return s;
  const OnesReflection reflection(n);
  Eigen::MatrixXd y;
  SymmetricLowestEigenpairs(reflection.Project(laplacian), std::min(count, n - 1), s.values, y);
  s.vectors = reflection.Lift(y);
  s.by_robot = s.vectors.transpose();
  return s;
}

void SecularWeights(const ProjectedSpectrum& s, int a, int b, Eigen::VectorXd& c2) {
  c2 = (s.by_robot.col(a) - s.by_robot.col(b)).array().square();
}

double DowndatedMinEigenvalue(const ProjectedSpectrum& s, int a, int b, double sigma,
                              double resolution) {
  Eigen::VectorXd c2;
  SecularWeights(s, a, b, c2);
  return DowndatedMinEigenvalue(s.values, c2, sigma, resolution);
}

double DowndatedMinEigenvalue(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2, double sigma,
                              double resolution) {
  const double mu1 = mu(0);
  if (!(sigma > 0.0)) return mu1;
  // Below μ₁ the secular function is increasing from 0; at lo = μ₁ − σ‖c‖² it
  // is ≤ σ‖c‖²/(μ₁ − lo) = 1, so the root (or μ₁, when there is none) is in [lo, μ₁].
  double step = sigma * c2.sum() + resolution;
  double lo = mu1 - step;
  SecularAt at_lo = Secular(mu, c2, sigma, lo);
  while (at_lo.phi > 1.0) {  // only by rounding
    step *= 2.0;
    lo = mu1 - step;
    at_lo = Secular(mu, c2, sigma, lo);
  }
  if (!(at_lo.phi > 0.0)) return lo;  // φ ≡ 0 (underflow): nothing to bracket
  // G = 1/φ is concave and decreasing below μ₁ (a harmonic sum of positive
  // decreasing linear functions), and the root solves G = 1. A chord of G lies
  // below it, so the chord's crossing of 1 is ≤ the root; a tangent lies
  // above it, so Newton's step from hi is ≥ the root. Every point tried is
  // classified by φ ≤ 1 (a new lo) or φ > 1 (a new hi), as bisection would.
  double g_lo = 1.0 / at_lo.phi;
  double hi = mu1, g_hi = 0.0;  // G(μ₁) ≥ 0: a valid chord end
  SecularAt at_hi{0.0, 0.0};
  bool hi_evaluated = false;
  auto attempt = [&](double t) {
    if (!(t > lo && t < hi)) return;
    const SecularAt at = Secular(mu, c2, sigma, t);
    if (at.phi <= 1.0) {
      lo = t;
      g_lo = 1.0 / at.phi;
    } else {
      hi = t;
      g_hi = 1.0 / at.phi;
      at_hi = at;
      hi_evaluated = true;
    }
  };
  for (int iteration = 0; iteration < 200 && hi - lo > resolution; ++iteration) {
    const double width = hi - lo;
    if (hi_evaluated && at_hi.slope > 0.0)
      attempt(hi - at_hi.phi * (at_hi.phi - 1.0) / at_hi.slope);
    if (g_lo > g_hi) attempt(lo + (g_lo - 1.0) * (hi - lo) / (g_lo - g_hi));
    if (hi - lo > 0.5 * width) attempt(0.5 * (lo + hi));
  }
  return lo;
}

bool DowndatedMinEigenvalueAbove(const ProjectedSpectrum& s, int a, int b, double sigma,
                                 double theta) {
  Eigen::VectorXd c2;
  SecularWeights(s, a, b, c2);
  return DowndatedMinEigenvalueAbove(s.values, c2, sigma, theta);
}

double SecularFunction(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2, double sigma,
                       double t) {
  return Secular(mu, c2, sigma, t).phi;
}

bool DowndatedMinEigenvalueAbove(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2,
                                 double sigma, double theta) {
  if (!(theta < mu(0))) return false;
  if (!(sigma > 0.0)) return true;
  return Secular(mu, c2, sigma, theta).phi < 1.0;
}

}  // namespace gig::mas
