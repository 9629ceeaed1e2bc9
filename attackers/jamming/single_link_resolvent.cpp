#include "single_link_resolvent.h"

#include <algorithm>
#include <cmath>

#include "gig/mas/symmetric_eigen.h"

namespace gig::mas {

std::optional<SingleLinkResolvent> SingleLinkResolvent::At(const Eigen::MatrixXd& laplacian,
                                                           const ProjectedSpectrum& lowest,
                                                           double theta, double gamma) {
  const Eigen::Index n = laplacian.rows();
  const Eigen::MatrixXd& q = lowest.vectors;
  if (n < 2 || q.cols() > kMaxLifted || !(gamma > 0.0) || !std::isfinite(theta) || !q.allFinite())
    return std::nullopt;
  SingleLinkResolvent r;
  r.theta_ = theta;
  // A (its lower triangle is all that the Cholesky factorisation reads).
  r.inverse_ = laplacian;
  r.inverse_.array() += (theta + gamma) / static_cast<double>(n);
  r.inverse_.diagonal().array() -= theta;
  r.inverse_.selfadjointView<Eigen::Lower>().rankUpdate(q, gamma);
  if (!InvertPositiveDefinite(r.inverse_)) return std::nullopt;
  r.y_ = r.inverse_.selfadjointView<Eigen::Lower>() * q;
  Eigen::MatrixXd g = -q.transpose() * r.y_;
  g.diagonal().array() += 1.0 / gamma;
  g = 0.5 * (g + g.transpose()).eval();
  const Eigen::LLT<Eigen::MatrixXd> llt(g);
  if (llt.info() != Eigen::Success) return std::nullopt;
  r.g_lower_ = llt.matrixL();
  if (!r.inverse_.allFinite() || !r.y_.allFinite() || !r.g_lower_.allFinite()) return std::nullopt;
  return r;
}

double SingleLinkResolvent::Quadratic(int a, int b) const {
  const int hi = std::max(a, b), lo = std::min(a, b);
  const double direct = inverse_(a, a) + inverse_(b, b) - 2.0 * inverse_(hi, lo);
  // z = Qᵀ A⁻¹ b, then ‖G_L⁻¹ z‖² by forward substitution (K is a few).
  const Eigen::Index k = g_lower_.rows();
  double sum = 0.0;
  double t[kMaxLifted];
  for (Eigen::Index i = 0; i < k; ++i) {
    double v = y_(a, i) - y_(b, i);
    for (Eigen::Index j = 0; j < i; ++j) v -= g_lower_(i, j) * t[j];
    t[i] = v / g_lower_(i, i);
    sum += t[i] * t[i];
  }
  return direct + sum;
}

}  // namespace gig::mas
