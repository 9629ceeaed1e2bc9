// Cross-check of the SDP solvers (sdp_solvers.h) against each other on random
// programs that use every kind of constraint of gig::ConvexProgram (LMIs of
// several sizes, a 1×1 LMI, second-order cones, linear inequalities and
// equalities): every solver reaches a feasible optimum and all optima agree
// to 1e-6. Each program is strictly feasible at y = 0 and bounded (a cone
// ‖y‖ ≤ R), so its optimum exists and is unique in value.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "gig/convex_program.h"
#include "gig/solver.h"
#include "sdp_solvers.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

ConvexProgram RandomProgram(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> size(2, 9);
  const int nv = 3 + static_cast<int>(seed % 4);
  ConvexProgram program(nv);
  for (int i = 0; i < nv; ++i) program.objective()(i) = normal(rng);

  for (int b = 0; b < 3; ++b) {  // F0 ≻ 0, so y = 0 is strictly feasible
    const int s = b == 2 ? 1 : size(rng);
    LmiBlock block;
    const Eigen::MatrixXd r = RandomSymmetric(s, rng);
    block.constant = r * r.transpose() / s + Eigen::MatrixXd::Identity(s, s);
    for (int i = 0; i < nv; ++i) block.coefficients.push_back(RandomSymmetric(s, rng).sparseView());
    block.label = "random " + std::to_string(b);
    program.AddLmi(block);
  }

  SecondOrderCone ball;  // ‖y‖ ≤ 3: bounded
  ball.a = Eigen::MatrixXd::Identity(nv, nv);
  ball.b = Eigen::VectorXd::Zero(nv);
  ball.g = Eigen::VectorXd::Zero(nv);
  ball.h = 3.0;
  program.AddCone(ball);
  SecondOrderCone tilted;  // ‖A y + b‖ ≤ gᵀy + h with h > ‖b‖
  tilted.a = Eigen::MatrixXd(2, nv);
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < nv; ++i) tilted.a(r, i) = normal(rng);
  tilted.b = Eigen::Vector2d(0.3 * normal(rng), 0.3 * normal(rng));
  tilted.g = Eigen::VectorXd(nv);
  for (int i = 0; i < nv; ++i) tilted.g(i) = 0.5 * normal(rng);
  tilted.h = 1.0 + tilted.b.norm();
  program.AddCone(tilted);

  for (int k = 0; k < 4; ++k) {
    Eigen::RowVectorXd g(nv);
    for (int i = 0; i < nv; ++i) g(i) = normal(rng);
    program.AddInequality(g, 0.5 + std::abs(normal(rng)));
  }
  if (seed % 2 == 0) {  // an equality through 0
    Eigen::RowVectorXd e(nv);
    for (int i = 0; i < nv; ++i) e(i) = normal(rng);
    program.AddEquality(e, 0.0);
  }
  return program;
}

TEST(SdpCrossCheck, AllSolversReachTheSameOptimumOnRandomPrograms) {
  const auto& names = testing_solvers::SdpSolverNames();
  ASSERT_GE(names.size(), 2u);
  for (unsigned seed = 0; seed < 24; ++seed) {
    const ConvexProgram program = RandomProgram(seed);
    double reference = std::nan("");
    for (const std::string& name : names) {
      const SolveResult r = testing_solvers::MakeSdpSolver(name)->Solve(program);
      ASSERT_EQ(r.status, SolveStatus::kOptimal) << "seed " << seed << " " << name << ": "
                                                 << r.solver_message;
      EXPECT_LE(program.MaxViolation(r.y), 1e-6) << "seed " << seed << " " << name;
      if (std::isnan(reference))
        reference = r.objective;
      else
        EXPECT_NEAR(r.objective, reference, 1e-6) << "seed " << seed << " " << name << " vs "
                                                  << names.front();
    }
  }
}

}  // namespace
}  // namespace gig
