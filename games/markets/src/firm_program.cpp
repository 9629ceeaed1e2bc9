#include "gig/markets/firm_program.h"

namespace gig::markets {

NonlinearProgram FirmProgram(const MarketModel& model, const MarketState& state, int firm,
                             int follower, FollowerBranch branch) {
  // The tax t is a cost of every unit sold: each firm's margin is P − cᵢ − t.
  const double a = model.a, b = model.b, c = UnitCost(model, state, firm);
  if (follower < 0) {
    const double rest = state.TotalExcept(firm);
    NonlinearProgram p(1);
    p.SetBounds(0, 0.0, kInfinity);
    p.SetStart(Eigen::VectorXd::Constant(1, state.quantity(firm)));
    SmoothFunction f;
    f.value = [=](const Eigen::VectorXd& x) { return -(a - b * (rest + x[0]) - c) * x[0]; };
    f.gradient = [=](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
      g[0] = -(a - b * rest - c) + 2.0 * b * x[0];
    };
    f.hessian = [=](const Eigen::VectorXd&, Eigen::MatrixXd& h) { h(0, 0) = 2.0 * b; };
    f.label = "−profit of " + model.firms[firm].name;
    p.SetObjective(std::move(f));
    return p;
  }
  const double cf = UnitCost(model, state, follower);
  const double rest = state.TotalExcept(firm, follower);
  NonlinearProgram p(2);
  p.SetBounds(0, 0.0, kInfinity);
  const bool out = branch == FollowerBranch::kFollowerOut;
  p.SetBounds(1, 0.0, out ? 0.0 : kInfinity);
  Eigen::VectorXd start(2);
  start << state.quantity(firm), out ? 0.0 : state.quantity(follower);
  p.SetStart(start);
  SmoothFunction f;
  f.value = [=](const Eigen::VectorXd& x) {
    return -(a - b * (rest + x[0] + x[1]) - c) * x[0];
  };
  f.gradient = [=](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g[0] = -(a - b * (rest + x[0] + x[1]) - c) + b * x[0];
    g[1] = b * x[0];
  };
  f.hessian = [=](const Eigen::VectorXd&, Eigen::MatrixXd& h) {
    h(0, 0) = 2.0 * b;
    h(0, 1) = h(1, 0) = b;
  };
  f.label = "−profit of " + model.firms[firm].name;
  p.SetObjective(std::move(f));
  // F's marginal profit at q_F: a − c_F − b(R₋ + q_L) − 2b q_F (q_F = 0 when out).
  SmoothFunction foc;
  foc.value = [=](const Eigen::VectorXd& x) { return a - cf - b * (rest + x[0]) - 2.0 * b * x[1]; };
  foc.gradient = [=](const Eigen::VectorXd&, Eigen::VectorXd& g) {
    g[0] = -b;
    g[1] = -2.0 * b;
  };
  foc.hessian = [](const Eigen::VectorXd&, Eigen::MatrixXd&) {};
  foc.label = (out ? "follower " + model.firms[follower].name + " stays out"
                   : "first-order condition of follower " + model.firms[follower].name);
  p.AddConstraint(std::move(foc), out ? -kInfinity : 0.0, 0.0);
  return p;
}

}  // namespace gig::markets
