#include "gig/nonlinear_program.h"

#include <algorithm>
#include <cmath>

#include "gig/error.h"

namespace gig {

NonlinearProgram::NonlinearProgram(int num_variables)
    : num_variables_(num_variables),
      lower_(Eigen::VectorXd::Constant(std::max(num_variables, 0), -kInfinity)),
      upper_(Eigen::VectorXd::Constant(std::max(num_variables, 0), kInfinity)),
      start_(Eigen::VectorXd::Zero(std::max(num_variables, 0))) {
  if (num_variables < 1) throw SolverError("a nonlinear program needs at least one variable");
  objective_.value = [](const Eigen::VectorXd&) { return 0.0; };
  objective_.gradient = [](const Eigen::VectorXd&, Eigen::VectorXd& g) { g.setZero(); };
  objective_.hessian = [](const Eigen::VectorXd&, Eigen::MatrixXd&) {};
  objective_.label = "objective";
}

void NonlinearProgram::SetBounds(int i, double lower, double upper) {
  if (i < 0 || i >= num_variables_)
    throw SolverError("nonlinear program: no variable " + std::to_string(i));
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
    throw SolverError("nonlinear program: variable " + std::to_string(i) +
                      " has bounds in the wrong order");
  lower_[i] = lower;
  upper_[i] = upper;
}

void NonlinearProgram::SetStart(const Eigen::VectorXd& start) {
  if (start.size() != num_variables_)
    throw SolverError("nonlinear program: starting point of the wrong size");
  start_ = start;
}

namespace {
void CheckFunction(const SmoothFunction& f, const std::string& what) {
  if (!f.value || !f.gradient)
    throw SolverError("nonlinear program: " + what + " '" + f.label +
                      "' needs a value and a gradient");
}
}  // namespace

void NonlinearProgram::SetObjective(SmoothFunction objective) {
  CheckFunction(objective, "objective");
  if (objective.label.empty()) objective.label = "objective";
  objective_ = std::move(objective);
}

void NonlinearProgram::AddConstraint(SmoothFunction function, double lower, double upper) {
  CheckFunction(function, "constraint");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper)
    throw SolverError("nonlinear program: constraint '" + function.label +
                      "' has bounds in the wrong order");
  if (function.label.empty()) function.label = "constraint " + std::to_string(constraints_.size());
  constraints_.push_back({std::move(function), lower, upper});
}

bool NonlinearProgram::HasExactHessian() const {
  if (!objective_.hessian) return false;
  for (const auto& c : constraints_)
    if (!c.function.hessian) return false;
  return true;
}

namespace {
// Violation of lo ≤ v ≤ hi.
double Violation(double v, double lo, double hi) {
  if (std::isnan(v)) return kInfinity;
  return std::max({0.0, lo - v, v - hi});
}
}  // namespace

double NonlinearProgram::MaxViolation(const Eigen::VectorXd& x) const {
  if (x.size() != num_variables_) return kInfinity;
  double worst = 0.0;
  for (int i = 0; i < num_variables_; ++i)
    worst = std::max(worst, Violation(x[i], lower_[i], upper_[i]));
  for (const auto& c : constraints_)
    worst = std::max(worst, Violation(c.function.value(x), c.lower, c.upper));
  return worst;
}

std::string NonlinearProgram::MostViolated(const Eigen::VectorXd& x) const {
  if (x.size() != num_variables_) return "the point's size";
  double worst = 0.0;
  std::string label;
  for (int i = 0; i < num_variables_; ++i) {
    const double v = Violation(x[i], lower_[i], upper_[i]);
    if (v > worst) worst = v, label = "bounds of variable " + std::to_string(i);
  }
  for (const auto& c : constraints_) {
    const double v = Violation(c.function.value(x), c.lower, c.upper);
    if (v > worst) worst = v, label = c.function.label;
  }
  return label;
}

double NonlinearProgram::KktResidual(const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& multipliers,
                                     double active_tolerance) const {
  if (x.size() != num_variables_ || multipliers.size() != num_constraints()) return kInfinity;
  const int n = num_variables_;
  Eigen::VectorXd stationarity(n), g(n);
  objective_.gradient(x, stationarity);
  double worst = 0.0;
  for (int j = 0; j < num_constraints(); ++j) {
    const NonlinearConstraint& c = constraints_[j];
    const double lambda = multipliers[j];
    g.setZero();
    c.function.gradient(x, g);
    stationarity += lambda * g;
    const double v = c.function.value(x);
    const bool at_lower = v <= c.lower + active_tolerance * (1.0 + std::abs(c.lower));
    const bool at_upper = v >= c.upper - active_tolerance * (1.0 + std::abs(c.upper));
    // L = f + Σ λⱼ gⱼ: λ ≥ 0 pushes g down (active upper bound), λ ≤ 0 up.
    if (lambda > 0 && !at_upper) worst = std::max(worst, lambda);
    if (lambda < 0 && !at_lower) worst = std::max(worst, -lambda);
  }
  for (int i = 0; i < n; ++i) {
    const bool at_lower = x[i] <= lower_[i] + active_tolerance * (1.0 + std::abs(lower_[i]));
    const bool at_upper = x[i] >= upper_[i] - active_tolerance * (1.0 + std::abs(upper_[i]));
    const double r = stationarity[i];
    double residual = std::abs(r);
    if (at_lower && at_upper) residual = 0.0;          // fixed variable
    else if (at_lower) residual = std::max(0.0, -r);  // z_L = r ≥ 0 absorbs it
    else if (at_upper) residual = std::max(0.0, r);   // z_U = −r ≥ 0 absorbs it
    worst = std::max(worst, residual);
  }
  return worst;
}

}  // namespace gig
