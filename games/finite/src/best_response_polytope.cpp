#include "gig/finite/best_response_polytope.h"

#include "gig/error.h"
#include "gig/finite/normal_form.h"

namespace gig::finite {

double PayoffScale(const Eigen::MatrixXd& m) {
  const double range = m.maxCoeff() - m.minCoeff();
  if (range > 0.0) return range;
  const double size = m.cwiseAbs().maxCoeff();
  return size > 0.0 ? size : 1.0;
}

Eigen::MatrixXd PositiveUnitPayoffs(const Eigen::MatrixXd& m) {
  const double lo = m.minCoeff(), range = m.maxCoeff() - lo;
  if (!(range > 0.0)) return Eigen::MatrixXd::Ones(m.rows(), m.cols());
  // (M − min M)/range first: in [0, 1] whatever the payoffs' scale.
  return ((m.array() - lo) / range + 1.0) / 2.0;
}

BestResponsePolytopes MakeBestResponsePolytopes(const Eigen::MatrixXd& a,
                                                const Eigen::MatrixXd& b) {
  ValidateBimatrix(a, b, "best-response polytopes");
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  BestResponsePolytopes polytopes;
  polytopes.p_matrix.resize(m + n, m);
  polytopes.p_matrix << -Eigen::MatrixXd::Identity(m, m), PositiveUnitPayoffs(b).transpose();
  polytopes.p_rhs.resize(m + n);
  polytopes.p_rhs << Eigen::VectorXd::Zero(m), Eigen::VectorXd::Ones(n);
  polytopes.q_matrix.resize(m + n, n);
  polytopes.q_matrix << PositiveUnitPayoffs(a), -Eigen::MatrixXd::Identity(n, n);
  polytopes.q_rhs.resize(m + n);
  polytopes.q_rhs << Eigen::VectorXd::Ones(m), Eigen::VectorXd::Zero(n);
  return polytopes;
}

Eigen::VectorXd ToProbabilities(const Eigen::VectorXd& v) {
  const double s = v.sum();
  if (!(s > 0.0)) throw Error("best-response polytope: the point 0 is not a strategy");
  return (v / s).cwiseMax(0.0);  // rounding may leave −1e-17 where 0 is meant
}

}  // namespace gig::finite
