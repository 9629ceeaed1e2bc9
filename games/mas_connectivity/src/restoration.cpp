#include "gig/mas/restoration.h"

#include <algorithm>
#include <cmath>

#include "gig/error.h"

namespace gig::mas {

namespace {

// The pairs with at least one controlled robot, as in operator_program.cpp.
std::vector<std::pair<int, int>> ConstrainedPairs(int n, const std::vector<int>& controlled) {
  std::vector<bool> is_controlled(n, false);
  for (int r : controlled) is_controlled[r] = true;
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (is_controlled[i] || is_controlled[j]) pairs.emplace_back(i, j);
  return pairs;
}

}  // namespace

double MinDistanceShortfall(const Model& model, const Eigen::MatrixXd& positions,
                            const std::vector<int>& controlled) {
  double worst = -kInfinity;
  for (const auto& [i, j] : ConstrainedPairs(model.num_robots(), controlled))
    worst = std::max(worst, model.MinDistance(i, j) - (positions.row(i) - positions.row(j)).norm());
  return worst;
}

RestorationProgram BuildRestorationProgram(const RestorationProblem& pb) {
  if (pb.model == nullptr || pb.controlled.empty())
    throw SolverError("restoration: needs a model and at least one controlled robot");
  const Model& model = *pb.model;
  const int n = model.num_robots();
  const int m = static_cast<int>(pb.controlled.size());
  // slot[r]: the index of robot r among the controlled (its variables 2k, 2k+1), or −1.
  std::vector<int> slot(n, -1);
  for (int k = 0; k < m; ++k) slot[pb.controlled[k]] = k;

  RestorationProgram out{NonlinearProgram(2 * m), ConstrainedPairs(n, pb.controlled)};
  NonlinearProgram& p = out.program;

  SmoothFunction objective;
  objective.value = [](const Eigen::VectorXd& d) { return d.squaredNorm(); };
  objective.gradient = [](const Eigen::VectorXd& d, Eigen::VectorXd& g) { g = 2.0 * d; };
  objective.hessian = [](const Eigen::VectorXd& d, Eigen::MatrixXd& h) {
    h = 2.0 * Eigen::MatrixXd::Identity(d.size(), d.size());
  };
  objective.label = "Σ‖δ‖²";
  p.SetObjective(std::move(objective));

  const Eigen::MatrixXd x = pb.positions;
  for (const auto& [i, j] : out.pairs) {
    const int si = slot[i], sj = slot[j];
    // The pair's (x, y) difference at δ, its altitude difference fixed.
    const Eigen::Vector2d base = (x.row(i) - x.row(j)).head<2>().transpose();
    const double dz = x(i, 2) - x(j, 2);
    auto diff = [=](const Eigen::VectorXd& d) {
      Eigen::Vector2d v = base;
      if (si >= 0) v += d.segment<2>(2 * si);
      if (sj >= 0) v -= d.segment<2>(2 * sj);
      return v;
    };
    SmoothFunction f;
    f.value = [=](const Eigen::VectorXd& d) { return diff(d).squaredNorm() + dz * dz; };
    f.gradient = [=](const Eigen::VectorXd& d, Eigen::VectorXd& g) {
      g.setZero();
      const Eigen::Vector2d v = 2.0 * diff(d);
      if (si >= 0) g.segment<2>(2 * si) += v;
      if (sj >= 0) g.segment<2>(2 * sj) -= v;
    };
    f.hessian = [=](const Eigen::VectorXd&, Eigen::MatrixXd& h) {
      const Eigen::Matrix2d two = 2.0 * Eigen::Matrix2d::Identity();
      if (si >= 0) h.block<2, 2>(2 * si, 2 * si) += two;
      if (sj >= 0) h.block<2, 2>(2 * sj, 2 * sj) += two;
      if (si >= 0 && sj >= 0) {
        h.block<2, 2>(2 * si, 2 * sj) -= two;
        h.block<2, 2>(2 * sj, 2 * si) -= two;
      }
    };
    f.label = "distance " + model.robot_ids()[i] + "–" + model.robot_ids()[j];
    const double rho = model.MinDistance(i, j);
    p.AddConstraint(std::move(f), rho * rho * (1.0 + kRestorationMargin), kInfinity);
  }

  for (int k = 0; k < m; ++k) {
    SmoothFunction f;
    f.value = [k](const Eigen::VectorXd& d) { return d.segment<2>(2 * k).squaredNorm(); };
    f.gradient = [k](const Eigen::VectorXd& d, Eigen::VectorXd& g) {
      g.setZero();
      g.segment<2>(2 * k) = 2.0 * d.segment<2>(2 * k);
    };
    f.hessian = [k](const Eigen::VectorXd&, Eigen::MatrixXd& h) {
      h.block<2, 2>(2 * k, 2 * k) += 2.0 * Eigen::Matrix2d::Identity();
    };
    f.label = "move limit of " + model.robot_ids()[pb.controlled[k]];
    p.AddConstraint(std::move(f), -kInfinity, pb.max_move * pb.max_move);
  }
  return out;
}

Restoration Restore(const RestorationProblem& problem, NonlinearSolver& solver) {
  const RestorationProgram built = BuildRestorationProgram(problem);
  Restoration r;
  r.solve = solver.Solve(built.program);
  const int m = static_cast<int>(problem.controlled.size());
  r.displacement = Eigen::MatrixXd::Zero(m, 3);
  if (IsUsable(r.solve.status))
    for (int k = 0; k < m; ++k) r.displacement.row(k).head<2>() = r.solve.y.segment<2>(2 * k);
  return r;
}

}  // namespace gig::mas
