#include "gig/convex_program.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "gig/error.h"

namespace gig {

ConvexProgram::ConvexProgram(int num_variables)
    : num_variables_(num_variables),
      objective_(Eigen::VectorXd::Zero(num_variables)),
      g_(0, num_variables),
      h_(0),
      e_(0, num_variables),
      f_(0) {
  if (num_variables < 1) throw SolverError("a convex program needs at least one variable");
}

void ConvexProgram::AddLmi(LmiBlock block) {
  const auto size = block.constant.rows();
  if (size < 1 || block.constant.cols() != size)
    throw SolverError("LMI '" + block.label + "': constant term must be square and non-empty");
  if (static_cast<int>(block.coefficients.size()) != num_variables_)
    throw SolverError("LMI '" + block.label + "': needs one coefficient per variable");
  auto check = [&](const Eigen::MatrixXd& m) {
    if (m.rows() != size || m.cols() != size)
      throw SolverError("LMI '" + block.label + "': coefficient of the wrong size");
    const double scale = 1.0 + m.cwiseAbs().maxCoeff();
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
      throw SolverError("LMI '" + block.label + "': matrix is not symmetric");
  };
  check(block.constant);
  for (const auto& c : block.coefficients) check(c);
  lmis_.push_back(std::move(block));
}

void ConvexProgram::AddCone(SecondOrderCone cone) {
  if (cone.a.cols() != num_variables_ || cone.b.size() != cone.a.rows() ||
      cone.g.size() != num_variables_)
    throw SolverError("cone '" + cone.label + "': dimensions do not match the variables");
  cones_.push_back(std::move(cone));
}

void ConvexProgram::AddInequality(const Eigen::RowVectorXd& g, double h) {
  if (g.size() != num_variables_) throw SolverError("inequality of the wrong length");
  g_.conservativeResize(g_.rows() + 1, Eigen::NoChange);
  g_.row(g_.rows() - 1) = g;
  h_.conservativeResize(h_.size() + 1);
  h_(h_.size() - 1) = h;
}

void ConvexProgram::AddEquality(const Eigen::RowVectorXd& e, double f) {
  if (e.size() != num_variables_) throw SolverError("equality of the wrong length");
  e_.conservativeResize(e_.rows() + 1, Eigen::NoChange);
  e_.row(e_.rows() - 1) = e;
  f_.conservativeResize(f_.size() + 1);
  f_(f_.size() - 1) = f;
}

double ConvexProgram::MaxViolation(const Eigen::VectorXd& y) const {
  double worst = 0.0;
  for (const auto& block : lmis_) {
    Eigen::MatrixXd m = block.constant;
    for (int i = 0; i < num_variables_; ++i) m += y(i) * block.coefficients[i];
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
    worst = std::max(worst, -eig.eigenvalues().minCoeff());
  }
  for (const auto& cone : cones_) {
    worst = std::max(worst, (cone.a * y + cone.b).norm() - cone.g.dot(y) - cone.h);
  }
  if (g_.rows() > 0) worst = std::max(worst, (g_ * y - h_).maxCoeff());
  if (e_.rows() > 0) worst = std::max(worst, (e_ * y - f_).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace gig
