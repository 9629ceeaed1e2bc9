// Exact feasibility restoration (gig/mas/restoration.h) solved by Ipopt,
// against closed-form restorations (two robots, one or both movable; a
// cross-layer pair), and for a nonconvex cluster: the returned positions keep
// every exact minimum distance and move limit, and the first-order (KKT)
// residual is below tolerance. Too small a move limit is reported infeasible.
#include <gtest/gtest.h>

#include <cmath>

#include "gig/mas/restoration.h"
#include "gig/mas/weight_function.h"
#include "ipopt_solver.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

// Restoration does not look at weights; the model needs one.
struct ConstantWeight : WeightFunction {
  double Value(double) const override { return 1.0; }
  double Derivative(double) const override { return 0.0; }
};

// One ground layer (ρ = rho) at altitude 0 and, optionally, one air layer at
// altitude 1.2; cross-layer ρ = cross. No links: restoration ignores them.
std::shared_ptr<const Model> MakeModel(const Eigen::MatrixXd& ground, double rho,
                                       const Eigen::MatrixXd& air = Eigen::MatrixXd(0, 2),
                                       double cross = 1.5) {
  std::vector<Layer> layers;
  std::vector<std::string> ids;
  const int ng = static_cast<int>(ground.rows()), na = static_cast<int>(air.rows());
  Eigen::MatrixXd x(ng + na, 3);
  layers.push_back(Layer{"ugv", 0.0, rho, {}});
  for (int k = 0; k < ng; ++k) {
    layers[0].robots.push_back(k);
    ids.push_back("ugv." + std::to_string(k + 1));
    x.row(k) << ground(k, 0), ground(k, 1), 0.0;
  }
  if (na > 0) {
    layers.push_back(Layer{"uav", 1.2, rho, {}});
    for (int k = 0; k < na; ++k) {
      layers[1].robots.push_back(ng + k);
      ids.push_back("uav." + std::to_string(k + 1));
      x.row(ng + k) << air(k, 0), air(k, 1), 1.2;
    }
  }
  return std::make_shared<Model>(layers, ids, x, std::vector<Link>{}, cross,
                                 std::make_shared<ConstantWeight>());
}

// The distance restoration aims at: ρ (1 + margin)^½. Ipopt reaches it up to
// its bound relaxation (10⁻⁸ of ρ², relative), so closed forms are compared
// to kClose, and the exact distances, the point of it all, with no tolerance.
double Target(double rho) { return rho * std::sqrt(1.0 + kRestorationMargin); }
constexpr double kClose = 1e-7;

double Distance(const Eigen::MatrixXd& x, const Restoration& r, const std::vector<int>& moved,
                int i, int j) {
  Eigen::MatrixXd y = x;
  for (std::size_t k = 0; k < moved.size(); ++k) y.row(moved[k]) += r.displacement.row(k);
  return (y.row(i) - y.row(j)).norm();
}

TEST(Restoration, TwoMovableRobotsMoveApartSymmetrically) {
  Eigen::MatrixXd g(2, 2);
  g << 0, 0, 0.6, 0;
  auto model = MakeModel(g, 1.0);
  IpoptSolver ipopt;
  const RestorationProblem pb{model.get(), model->initial_positions(), {0, 1}, 0.5};
  const Restoration r = Restore(pb, ipopt);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
  const double s = (Target(1.0) - 0.6) / 2;  // each moves half the shortfall, along the line
  EXPECT_NEAR(r.displacement(0, 0), -s, kClose);
  EXPECT_NEAR(r.displacement(1, 0), s, kClose);
  EXPECT_NEAR(r.displacement(0, 1), 0.0, kClose);
  EXPECT_NEAR(r.displacement(1, 1), 0.0, kClose);
  EXPECT_NEAR(r.solve.objective, 2 * s * s, kClose);
  EXPECT_GE(Distance(model->initial_positions(), r, {0, 1}, 0, 1), 1.0);
}

TEST(Restoration, OneMovableRobotMovesTheWholeShortfall) {
  Eigen::MatrixXd g(2, 2);
  g << 0, 0, 0, 0.6;
  auto model = MakeModel(g, 1.0);
  IpoptSolver ipopt;
  const Restoration r = Restore({model.get(), model->initial_positions(), {1}, 0.5}, ipopt);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
  EXPECT_NEAR(r.displacement(0, 0), 0.0, kClose);
  EXPECT_NEAR(r.displacement(0, 1), Target(1.0) - 0.6, kClose);
  EXPECT_EQ(r.displacement(0, 2), 0.0);
  EXPECT_GE(Distance(model->initial_positions(), r, {1}, 0, 1), 1.0);
}

// uav above (0, 0) at 1.2, ugv at (0.5, 0) on the ground, ρ₁₂ = 1.5: the uav
// needs a horizontal separation h with h² + 1.2² = ρ₁₂²(1 + margin).
TEST(Restoration, CrossLayerPairUsesTheExactThreeDimensionalDistance) {
  Eigen::MatrixXd g(1, 2), a(1, 2);
  g << 0.5, 0;
  a << 0, 0;
  auto model = MakeModel(g, 1.0, a, 1.5);
  IpoptSolver ipopt;
  const Restoration r = Restore({model.get(), model->initial_positions(), {1}, 1.0}, ipopt);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
  const double h = std::sqrt(Target(1.5) * Target(1.5) - 1.44);
  EXPECT_NEAR(r.displacement(0, 0), -(h - 0.5), kClose);
  EXPECT_NEAR(r.displacement(0, 1), 0.0, kClose);
  EXPECT_GE(Distance(model->initial_positions(), r, {1}, 0, 1), 1.5);
}

TEST(Restoration, ClusterIsRestoredExactlyWithSmallKktResidual) {
  Eigen::MatrixXd g(5, 2);
  g << 0, 0, 0.4, 0.1, 0.1, 0.5, 0.7, 0.6, 2.0, 2.0;  // the last is far from all
  auto model = MakeModel(g, 1.0);
  const std::vector<int> controlled{0, 1, 2, 3};
  const double max_move = 1.0;
  ASSERT_GT(MinDistanceShortfall(*model, model->initial_positions(), controlled), 0.5);
  const RestorationProblem pb{model.get(), model->initial_positions(), controlled, max_move};
  const RestorationProgram built = BuildRestorationProgram(pb);
  EXPECT_EQ(built.pairs.size(), 10u);  // every pair has a controlled robot
  IpoptSolver ipopt;
  const Restoration r = Restore(pb, ipopt);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
  Eigen::MatrixXd x = model->initial_positions();
  for (std::size_t k = 0; k < controlled.size(); ++k) {
    x.row(controlled[k]) += r.displacement.row(k);
    EXPECT_LE(r.displacement.row(k).norm(), max_move);
  }
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) EXPECT_GE((x.row(i) - x.row(j)).norm(), 1.0) << i << "," << j;
  EXPECT_LE(MinDistanceShortfall(*model, x, controlled), 0.0);
  EXPECT_LT(built.program.KktResidual(r.solve.y, r.solve.multipliers), 1e-6);
}

TEST(Restoration, MoveLimitTooSmallIsReportedInfeasible) {
  Eigen::MatrixXd g(2, 2);
  g << 0, 0, 0.6, 0;  // 0.4 short, each may move 0.1
  auto model = MakeModel(g, 1.0);
  IpoptSolver ipopt;
  const Restoration r = Restore({model.get(), model->initial_positions(), {0, 1}, 0.1}, ipopt);
  EXPECT_EQ(r.solve.status, SolveStatus::kInfeasible) << r.solve.solver_message;
  EXPECT_EQ(r.displacement.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Restoration, ShortfallIsTheWorstPairInvolvingAControlledRobot) {
  Eigen::MatrixXd g(3, 2);
  g << 0, 0, 0.3, 0, 5, 0.2;
  auto model = MakeModel(g, 1.0);
  const Eigen::MatrixXd& x = model->initial_positions();
  EXPECT_NEAR(MinDistanceShortfall(*model, x, {0}), 0.7, 1e-15);
  EXPECT_NEAR(MinDistanceShortfall(*model, x, {2}), 1.0 - std::hypot(4.7, 0.2), 1e-15);
}

}  // namespace
}  // namespace gig::mas
