// IpoptSolver against nonlinear programs whose solutions are known in closed
// form: Rosenbrock, projections onto a half-space, a line and the outside of
// a disk (nonconvex), an infeasible program, and the solver's own contract
// (status mapping, positive checks, no output, serialised solves).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "gig/error.h"
#include "ipopt_solver.h"

namespace gig {
namespace GIG_TEST_LOCAL {

// f(x) = (1 − x₀)² + 100 (x₁ − x₀²)², exact derivatives by hand.
SmoothFunction Rosenbrock() {
  SmoothFunction f;
  f.value = [](const Eigen::VectorXd& x) {
    return std::pow(1 - x[0], 2) + 100 * std::pow(x[1] - x[0] * x[0], 2);
  };
  f.gradient = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    g[0] = -2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] * x[0]);
    g[1] = 200 * (x[1] - x[0] * x[0]);
  };
  f.hessian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& h) {
    h(0, 0) = 2 - 400 * (x[1] - 3 * x[0] * x[0]);
    h(0, 1) = h(1, 0) = -400 * x[0];
    h(1, 1) = 200;
  };
  return f;
}

// ½‖x − p‖², exact Hessian.
SmoothFunction HalfSquaredDistance(const Eigen::VectorXd& p) {
  SmoothFunction f;
  f.value = [p](const Eigen::VectorXd& x) { return 0.5 * (x - p).squaredNorm(); };
  f.gradient = [p](const Eigen::VectorXd& x, Eigen::VectorXd& g) { g = x - p; };
  f.hessian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& h) {
    h = Eigen::MatrixXd::Identity(x.size(), x.size());
  };
  return f;
}

// aᵀx, exact (zero) Hessian.
SmoothFunction Linear(const Eigen::VectorXd& a, std::string label) {
  SmoothFunction f;
  f.value = [a](const Eigen::VectorXd& x) { return a.dot(x); };
  f.gradient = [a](const Eigen::VectorXd&, Eigen::VectorXd& g) { g = a; };
  f.hessian = [](const Eigen::VectorXd&, Eigen::MatrixXd&) {};
  f.label = std::move(label);
  return f;
}

// ‖x‖², exact Hessian.
SmoothFunction SquaredNorm(std::string label) {
  SmoothFunction f;
  f.value = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  f.gradient = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) { g = 2 * x; };
  f.hessian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& h) {
    h = 2 * Eigen::MatrixXd::Identity(x.size(), x.size());
  };
  f.label = std::move(label);
  return f;
}

TEST(IpoptSolver, RosenbrockWithExactHessianReachesOneOne) {
  NonlinearProgram p(2);
  p.SetObjective(Rosenbrock());
  p.SetStart(Eigen::Vector2d(-1.2, 1.0));
  ASSERT_TRUE(p.HasExactHessian());
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.y[0], 1.0, 1e-6);
  EXPECT_NEAR(r.y[1], 1.0, 1e-6);
  EXPECT_NEAR(r.objective, 0.0, 1e-10);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.solver_code, 0);
}

TEST(IpoptSolver, RosenbrockByAutomaticDifferentiationAndLimitedMemory) {
  NonlinearProgram p(2);
  p.SetObjective(Differentiate([](const auto& x) -> std::decay_t<decltype(x[0])> {
    return (1 - x[0]) * (1 - x[0]) + 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
  }));
  p.SetStart(Eigen::Vector2d(-1.2, 1.0));
  EXPECT_FALSE(p.HasExactHessian());
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
  EXPECT_NEAR(r.y[0], 1.0, 1e-6);
  EXPECT_NEAR(r.y[1], 1.0, 1e-6);
}

TEST(IpoptSolver, AutomaticGradientEqualsHandWrittenOne) {
  const SmoothFunction by_hand = Rosenbrock();
  const SmoothFunction automatic = Differentiate([](const auto& x) -> std::decay_t<decltype(x[0])> {
    return (1 - x[0]) * (1 - x[0]) + 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
  });
  const Eigen::Vector2d x(0.3, -0.7);
  Eigen::VectorXd g1(2), g2(2);
  by_hand.gradient(x, g1);
  automatic.gradient(x, g2);
  EXPECT_LT((g1 - g2).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(by_hand.value(x), automatic.value(x));
}

// min ½‖x − p‖² s.t. aᵀx ≤ β: x* = p − t a, λ = t = (aᵀp − β)/‖a‖² when positive.
TEST(IpoptSolver, ProjectionOntoHalfSpaceMatchesClosedFormKktPoint) {
  const Eigen::Vector3d pt(2.0, -1.0, 3.0), a(1.0, 2.0, 2.0);
  const double beta = 1.0;
  const double t = (a.dot(pt) - beta) / a.squaredNorm();
  ASSERT_GT(t, 0.0);
  NonlinearProgram p(3);
  p.SetObjective(HalfSquaredDistance(pt));
  p.AddConstraint(Linear(a, "half-space"), -kInfinity, beta);
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_LT((r.y - (pt - t * a)).cwiseAbs().maxCoeff(), 1e-7);
  ASSERT_EQ(r.multipliers.size(), 1);
  EXPECT_NEAR(r.multipliers[0], t, 1e-7);
  EXPECT_LT(p.KktResidual(r.y, r.multipliers), 1e-7);
}

// min (x₀ − 3)² + (x₁ − 1)² s.t. x₀ + x₁ = 1, x ≥ 0: the line's closest point
// (1.5, −0.5) is outside x₁ ≥ 0, so x* = (1, 0); ∂f/∂x₀ + λ = 0 gives λ = 4,
// and the bound's multiplier ∂f/∂x₁ + λ = 2 > 0 (strictly active).
TEST(IpoptSolver, EqualityWithActiveBoundMatchesClosedForm) {
  NonlinearProgram p(2);
  p.SetObjective(Differentiate([](const auto& x) -> std::decay_t<decltype(x[0])> {
    return (x[0] - 3) * (x[0] - 3) + (x[1] - 1) * (x[1] - 1);
  }));
  p.SetBounds(0, 0.0, kInfinity);
  p.SetBounds(1, 0.0, kInfinity);
  p.AddConstraint(Linear(Eigen::Vector2d(1, 1), "sum"), 1.0, 1.0);
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.y[0], 1.0, 1e-7);
  EXPECT_NEAR(r.y[1], 0.0, 1e-7);
  EXPECT_NEAR(r.multipliers[0], 4.0, 1e-6);
  EXPECT_LT(p.KktResidual(r.y, r.multipliers), 1e-6);
}

// Nonconvex: the point of {‖x‖ ≥ 1} closest to q inside the disk is q/‖q‖.
TEST(IpoptSolver, ClosestPointOutsideDiskIsRadialProjection) {
  const Eigen::Vector2d q(0.3, 0.4);
  NonlinearProgram p(2);
  p.SetObjective(HalfSquaredDistance(q));
  p.AddConstraint(SquaredNorm("outside the unit disk"), 1.0, kInfinity);
  p.SetStart(q);
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.y[0], 0.6, 1e-7);
  EXPECT_NEAR(r.y[1], 0.8, 1e-7);
  // x − q + 2λx = 0 with x = q/‖q‖: λ = (‖q‖ − 1)/2 = −0.25 (an active lower bound).
  EXPECT_NEAR(r.multipliers[0], -0.25, 1e-7);
  EXPECT_LT(p.KktResidual(r.y, r.multipliers), 1e-7);
  // Ipopt relaxes every bound by bound_relax_factor = 1e-8 (relative).
  EXPECT_LE(r.max_violation, 1e-8);
}

TEST(IpoptSolver, InfeasibleProgramIsReportedInfeasibleWithoutPoint) {
  // ‖x‖² ≤ 1 and x₀ ≥ 2 have no common point.
  NonlinearProgram p(2);
  p.SetObjective(SquaredNorm("objective"));
  p.AddConstraint(SquaredNorm("unit disk"), -kInfinity, 1.0);
  p.SetBounds(0, 2.0, kInfinity);
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
  EXPECT_EQ(r.solver_code, 2);
  EXPECT_NE(r.solver_message.find("Infeasible"), std::string::npos);
  EXPECT_EQ(r.y.size(), 0);
}

TEST(IpoptSolver, IterationLimitIsReportedAsSuch) {
  NonlinearProgram p(2);
  p.SetObjective(Rosenbrock());
  p.SetStart(Eigen::Vector2d(-1.2, 1.0));
  IpoptOptions o;
  o.max_iter = 2;
  IpoptSolver solver(o);
  const NonlinearResult r = solver.Solve(p);
  EXPECT_EQ(r.status, SolveStatus::kIterationLimit) << r.solver_message;
  EXPECT_EQ(r.y.size(), 0);
}

TEST(IpoptSolver, FunctionThatThrowsIsAFailureWithItsMessage) {
  NonlinearProgram p(1);
  SmoothFunction f;
  f.value = [](const Eigen::VectorXd&) -> double { throw std::runtime_error("model broke"); };
  f.gradient = [](const Eigen::VectorXd&, Eigen::VectorXd& g) { g.setZero(); };
  p.SetObjective(f);
  IpoptSolver solver;
  const NonlinearResult r = solver.Solve(p);
  EXPECT_FALSE(IsUsable(r.status));
  EXPECT_NE(r.solver_message.find("model broke"), std::string::npos) << r.solver_message;
}

TEST(IpoptSolver, ExactHessianRequestedWithoutOneIsAnError) {
  NonlinearProgram p(1);
  p.SetObjective(Differentiate([](const auto& x) -> std::decay_t<decltype(x[0])> { return x[0] * x[0]; }));
  IpoptOptions o;
  o.hessian = "exact";
  IpoptSolver solver(o);
  EXPECT_THROW(solver.Solve(p), SolverError);
}

TEST(IpoptSolver, PrintsNothing) {
  NonlinearProgram p(2);
  p.SetObjective(Rosenbrock());
  IpoptSolver solver;
  ::testing::internal::CaptureStdout();
  const NonlinearResult r = solver.Solve(p);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_TRUE(IsUsable(r.status));
  EXPECT_EQ(out, "");
}

TEST(IpoptSolver, ConcurrentSolvesAreSerialisedAndCorrect) {
  IpoptSolver solver;
  std::vector<Eigen::VectorXd> answers(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      NonlinearProgram p(2);
      p.SetObjective(HalfSquaredDistance(Eigen::Vector2d(0.3 * (k + 1), 0.4 * (k + 1)) / 4.0));
      p.AddConstraint(SquaredNorm("outside the unit disk"), 1.0, kInfinity);
      p.SetStart(Eigen::Vector2d(0.1, 0.1));
      const NonlinearResult r = solver.Solve(p);
      if (IsUsable(r.status)) answers[k] = r.y;
    });
  for (auto& t : threads) t.join();
  for (const auto& a : answers) {
    ASSERT_EQ(a.size(), 2);
    EXPECT_NEAR(a[0], 0.6, 1e-7);
    EXPECT_NEAR(a[1], 0.8, 1e-7);
  }
}

// One solver object keeps its Ipopt application between solves: the Hessian
// mode must follow each program, and a failed solve must not spoil the next.
TEST(IpoptSolver, OneSolverSolvesProgramsOfEitherHessianModeInTurn) {
  IpoptSolver solver;
  NonlinearProgram exact(2);
  exact.SetObjective(Rosenbrock());
  exact.SetStart(Eigen::Vector2d(-1.2, 1.0));
  NonlinearProgram approximate(2);
  approximate.SetObjective(Differentiate([](const auto& x) -> std::decay_t<decltype(x[0])> {
    return (x[0] - 0.5) * (x[0] - 0.5) + (x[1] + 2) * (x[1] + 2);
  }));
  NonlinearProgram infeasible(1);
  infeasible.AddConstraint(SquaredNorm("x² ≤ −1"), -kInfinity, -1.0);
  for (int round = 0; round < 2; ++round) {
    const NonlinearResult a = solver.Solve(exact);
    ASSERT_EQ(a.status, SolveStatus::kOptimal) << a.solver_message;
    EXPECT_NEAR(a.y[0], 1.0, 1e-6);
    EXPECT_FALSE(IsUsable(solver.Solve(infeasible).status));
    const NonlinearResult b = solver.Solve(approximate);
    ASSERT_TRUE(IsUsable(b.status)) << b.solver_message;
    EXPECT_NEAR(b.y[0], 0.5, 1e-6);
    EXPECT_NEAR(b.y[1], -2.0, 1e-6);
  }
}

TEST(IpoptSolver, IsANonlinearSolverNotAConicOne) {
  IpoptSolver solver;
  EXPECT_EQ(solver.Family(), ProgramClass::kNonlinear);
  Solver& as_solver = solver;
  EXPECT_NO_THROW(AsNonlinear(as_solver));
  try {
    AsConic(as_solver);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("a conic program was handed to a nonlinear solver"),
              std::string::npos)
        << e.what();
  }
}

TEST(Solver, AConicSolverIsNoNonlinearOne) {
  struct ConicOnly : ConicSolver {
    SolveResult Solve(const ConvexProgram&) override { return {}; }
  } conic;
  EXPECT_EQ(conic.Family(), ProgramClass::kConic);
  try {
    AsNonlinear(conic);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("a nonlinear program was handed to a conic solver"),
              std::string::npos)
        << e.what();
  }
}

TEST(NonlinearProgram, KktResidualDetectsWrongMultiplierAndWrongPoint) {
  // Half-space projection with its closed-form pair (x*, t).
  const Eigen::Vector2d pt(2.0, 2.0), a(1.0, 1.0);
  NonlinearProgram p(2);
  p.SetObjective(HalfSquaredDistance(pt));
  p.AddConstraint(Linear(a, "half-space"), -kInfinity, 2.0);
  const Eigen::Vector2d x(1.0, 1.0);  // t = 1
  EXPECT_LT(p.KktResidual(x, Eigen::VectorXd::Constant(1, 1.0)), 1e-14);
  EXPECT_NEAR(p.KktResidual(x, Eigen::VectorXd::Constant(1, 0.5)), 0.5, 1e-14);
  EXPECT_GT(p.KktResidual(Eigen::Vector2d(0.0, 0.0), Eigen::VectorXd::Constant(1, 1.0)), 0.5);
  EXPECT_EQ(p.MaxViolation(x), 0.0);
  EXPECT_NEAR(p.MaxViolation(Eigen::Vector2d(2.0, 1.5)), 1.5, 1e-14);
  EXPECT_EQ(p.MostViolated(Eigen::Vector2d(2.0, 1.5)), "half-space");
}

TEST(NonlinearProgram, RejectsBoundsInTheWrongOrder) {
  NonlinearProgram p(2);
  EXPECT_THROW(p.SetBounds(0, 1.0, 0.0), SolverError);
  EXPECT_THROW(p.SetBounds(2, 0.0, 1.0), SolverError);
  EXPECT_THROW(p.SetStart(Eigen::VectorXd::Zero(3)), SolverError);
  EXPECT_THROW(p.AddConstraint(SquaredNorm("c"), 1.0, 0.0), SolverError);
  EXPECT_THROW(NonlinearProgram(0), SolverError);
}

}  // namespace
}  // namespace gig
