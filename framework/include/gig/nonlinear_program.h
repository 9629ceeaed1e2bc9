// The neutral nonlinear program that players build and NLP solvers consume.
//
//   minimise    f(x)
//   subject to  lᵢ ≤ xᵢ ≤ uᵢ                 (variable bounds, ±∞ allowed)
//               gₗⱼ ≤ gⱼ(x) ≤ gᵤⱼ             (constraints; equal bounds: equality)
//
// Every function comes with its exact gradient: written by hand, or from
// Eigen's automatic differentiation (Differentiate, below). A function may
// also give its exact Hessian; when every function does, a solver may use the
// exact Hessian of the Lagrangian, otherwise it approximates it (limited-memory
// quasi-Newton). Nothing here knows about any solver; derivatives are dense
// (the programs gig builds are small).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

namespace gig {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A twice-differentiable f: ℝⁿ → ℝ.
struct SmoothFunction {
  std::function<double(const Eigen::VectorXd&)> value;
  // Writes ∇f(x) into `gradient` (sized n on entry).
  std::function<void(const Eigen::VectorXd&, Eigen::VectorXd& gradient)> gradient;
  // Optional: writes ∇²f(x) (symmetric, n × n, zero on entry).
  std::function<void(const Eigen::VectorXd&, Eigen::MatrixXd& hessian)> hessian;
  std::string label;  // for diagnostics ("distance uav.1–uav.2")
};

struct NonlinearConstraint {
  SmoothFunction function;
  double lower = -kInfinity;
  double upper = kInfinity;
};

class NonlinearProgram {
 public:
  // n variables, free, starting at 0, objective 0.
  explicit NonlinearProgram(int num_variables);

  int num_variables() const { return num_variables_; }
  int num_constraints() const { return static_cast<int>(constraints_.size()); }

  // Each setter checks dimensions and order of bounds, throws SolverError if wrong.
  void SetBounds(int i, double lower, double upper);
  void SetStart(const Eigen::VectorXd& start);
  void SetObjective(SmoothFunction objective);
  void AddConstraint(SmoothFunction function, double lower, double upper);

  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& start() const { return start_; }
  const SmoothFunction& objective() const { return objective_; }
  const std::vector<NonlinearConstraint>& constraints() const { return constraints_; }

  // True when the objective and every constraint give their Hessians.
  bool HasExactHessian() const;

  // Largest violation at x of any bound or constraint (0 when feasible).
  double MaxViolation(const Eigen::VectorXd& x) const;
  // The label of the bound or constraint violated most at x ("" when feasible).
  std::string MostViolated(const Eigen::VectorXd& x) const;

  // The first-order (KKT) residual at (x, λ): the ∞-norm of
  // ∇f(x) + Σⱼ λⱼ∇gⱼ(x) − z, where z, the bound multipliers, are chosen
  // optimally for the active bounds (sign-constrained), together with the
  // complementarity and sign violations of λ (λⱼ ≥ 0 at an active upper
  // bound, ≤ 0 at an active lower bound, 0 when inactive; `active_tolerance`
  // decides activity). Independent of any solver; for tests and checks.
  double KktResidual(const Eigen::VectorXd& x, const Eigen::VectorXd& multipliers,
                     double active_tolerance = 1e-6) const;

 private:
  int num_variables_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  Eigen::VectorXd start_;
  SmoothFunction objective_;
  std::vector<NonlinearConstraint> constraints_;
};

// A SmoothFunction from a generic functor `f(const Eigen::Matrix<T, -1, 1>&) -> T`,
// its gradient computed exactly by forward-mode automatic differentiation
// (Eigen's AutoDiffScalar). No Hessian: solvers approximate it. The functor
// must return T itself, not an expression of it (AutoDiff expressions refer to
// temporaries of the functor), so give generic lambdas a return type:
//   Differentiate([](const auto& x) -> std::decay_t<decltype(x[0])> { return x[0] * x[1]; })
template <typename Functor>
SmoothFunction Differentiate(Functor f, std::string label = "") {
  using Dual = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  SmoothFunction s;
  s.value = [f](const Eigen::VectorXd& x) { return static_cast<double>(f(x)); };
  s.gradient = [f](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
    const Eigen::Index n = x.size();
    Eigen::Matrix<Dual, Eigen::Dynamic, 1> ax(n);
    for (Eigen::Index i = 0; i < n; ++i) ax[i] = Dual(x[i], n, i);
    static_assert(std::is_same_v<decltype(f(ax)), Dual>,
                  "the functor must return its argument's scalar type (see Differentiate)");
    const Dual y = f(ax);
    gradient = y.derivatives().size() == n ? y.derivatives() : Eigen::VectorXd::Zero(n);
  };
  s.label = std::move(label);
  return s;
}

}  // namespace gig
