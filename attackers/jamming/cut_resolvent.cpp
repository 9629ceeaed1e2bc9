#include "cut_resolvent.h"

#include <cmath>

namespace gig::mas {

Resolvent ResolventAt(const ProjectedSpectrum& s, double theta) {
  Resolvent r;
  r.theta = theta;
  // Z = (Q D^½)(Q D^½)ᵀ, D = diag 1/(μᵢ − θ) > 0: one symmetric rank-k update.
  const Eigen::ArrayXd root = (s.values.array() - theta).inverse().sqrt();
  const Eigen::MatrixXd scaled = s.vectors * root.matrix().asDiagonal();
  const Eigen::Index n = s.vectors.rows();
  r.z = Eigen::MatrixXd::Zero(n, n);
  r.z.selfadjointView<Eigen::Lower>().rankUpdate(scaled);
  r.z.triangularView<Eigen::StrictlyUpper>() = r.z.transpose();
  return r;
}

CutResolvent::CutResolvent(const Resolvent& base, const std::vector<Link>& links,
                           const Eigen::VectorXd& weights, const std::vector<int>& cut)
    : base_(base) {
  const auto k = static_cast<Eigen::Index>(cut.size());
  const Eigen::Index n = base.z.rows();
  u_.resize(n, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Link& l = links[cut[j]];
    u_.col(j) = std::sqrt(weights(cut[j])) * (base.z.col(l.i) - base.z.col(l.j));
  }
  if (k == 0) return;
  Eigen::MatrixXd i_minus_m = Eigen::MatrixXd::Identity(k, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Link& l = links[cut[j]];
    const double sj = std::sqrt(weights(cut[j]));
    for (Eigen::Index c = 0; c < k; ++c) i_minus_m(c, j) -= sj * (u_(l.i, c) - u_(l.j, c));
  }
  i_minus_m = 0.5 * (i_minus_m + i_minus_m.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(i_minus_m);
  valid_ = eig.info() == Eigen::Success && eig.eigenvalues().allFinite() &&
           eig.eigenvalues()(0) >= 1e-6;
  if (valid_) inverse_ = i_minus_m.inverse();
}

void CutResolvent::Column(int a, int b, Eigen::VectorXd& out) const {
  out = base_.z.col(a) - base_.z.col(b);
  if (u_.cols() > 0) out.noalias() += u_ * (inverse_ * (u_.row(a) - u_.row(b)).transpose());
}

double CutResolvent::Quadratic(int a, int b) const {
  const Eigen::MatrixXd& z = base_.z;
  double q = z(a, a) + z(b, b) - 2.0 * z(a, b);
  if (u_.cols() > 0) {
    const Eigen::RowVectorXd y = u_.row(a) - u_.row(b);
    q += y * inverse_ * y.transpose();
  }
  return q;
}

double PairLargestEigenvalue(double p, double q, double m) {
  const double half = 0.5 * (p - q);
  return 0.5 * (p + q) + std::sqrt(half * half + m * m);
}

}  // namespace gig::mas
