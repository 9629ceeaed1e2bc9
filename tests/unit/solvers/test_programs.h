// Small programs with known optima shared by the solver tests.
#pragma once

#include <Eigen/Eigenvalues>
#include <initializer_list>
#include <random>

#include "gig/convex_program.h"

namespace gig {

inline Eigen::MatrixXd RandomSymmetric(int n, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
  return 0.5 * (a + a.transpose());
}

inline double MinEigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff();
}

// A random symmetric matrix shifted to λ_min = 1.
inline Eigen::MatrixXd RandomPositiveDefinite(int n, std::mt19937& rng) {
  Eigen::MatrixXd m = RandomSymmetric(n, rng);
  m += (1.0 - MinEigenvalue(m)) * Eigen::MatrixXd::Identity(n, n);
  return m;
}

// ‖(x₂ⱼ₋₁, x₂ⱼ)‖ ≤ rⱼ for each pair j = 1, …, `pairs` (variables 1 to 2·pairs),
// the radii 0.2 + 0.3(1 + u) with u drawn from `unit` (uniform on [−1, 1]):
// the move-limit cones of a restricted operator program.
inline void AddPairCones(ConvexProgram& program, int pairs, std::mt19937& rng,
                         std::uniform_real_distribution<double>& unit) {
  const int n = program.num_variables();
  for (int j = 0; j < pairs; ++j) {
    SecondOrderCone cone;
    cone.a = Eigen::MatrixXd::Zero(2, n);
    cone.a(0, 1 + 2 * j) = 1.0;
    cone.a(1, 2 + 2 * j) = 1.0;
    cone.b = Eigen::VectorXd::Zero(2);
    cone.g = Eigen::VectorXd::Zero(n);
    cone.h = 0.2 + 0.3 * (1.0 + unit(rng));
    program.AddCone(cone);
  }
}

// The LMI block  M − t·I ⪰ 0  in a program whose variable `t_index` is t.
inline LmiBlock ShiftedBlock(const Eigen::MatrixXd& m, int num_variables, int t_index) {
  LmiBlock block;
  block.constant = m;
  block.coefficients.assign(num_variables, SparseMatrix(m.rows(), m.cols()));
  block.coefficients[t_index] = -Eigen::MatrixXd::Identity(m.rows(), m.cols()).sparseView();
  return block;
}

// max t  s.t.  M − tI ⪰ 0: the optimum is λ_min(M).
inline ConvexProgram MinEigenvalueProgram(const Eigen::MatrixXd& m) {
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  program.AddLmi(ShiftedBlock(m, 1, 0));
  return program;
}

inline Eigen::RowVectorXd Row(std::initializer_list<double> values) {
  Eigen::RowVectorXd r(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) r(i++) = v;
  return r;
}

// max 3x + 2y  s.t.  x + y ≤ 4,  x + 3y ≤ 6,  x ≤ 3.5,  x, y ≥ 0.
// Vertices (0,0) (3.5,0) (3.5,0.5) (3,1) (0,2) with values 0, 10.5, 11.5, 11, 4:
// the optimum is the vertex (3.5, 0.5), value 11.5.
inline ConvexProgram SmallLp() {
  ConvexProgram program(2);
  program.objective() << 3.0, 2.0;
  program.AddInequality(Row({1, 1}), 4.0);
  program.AddInequality(Row({1, 3}), 6.0);
  program.AddInequality(Row({1, 0}), 3.5);
  program.AddInequality(Row({-1, 0}), 0.0);
  program.AddInequality(Row({0, -1}), 0.0);
  return program;
}

// max y  s.t.  [[y, 1], [1, −y]] ⪰ 0, which needs −y² − 1 ≥ 0: infeasible.
inline ConvexProgram InfeasibleLmiProgram() {
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  program.AddLmi(LmiBlock::FromDense((Eigen::MatrixXd(2, 2) << 0, 1, 1, 0).finished(),
                                     {(Eigen::MatrixXd(2, 2) << 1, 0, 0, -1).finished()}, "infeasible"));
  return program;
}

// max y1 + y2  s.t.  [[1 + y1, y2], [y2, 1 + y1]] ⪰ 0, i.e. |y2| ≤ 1 + y1: unbounded.
inline ConvexProgram UnboundedLmiProgram() {
  ConvexProgram program(2);
  program.objective() << 1.0, 1.0;
  program.AddLmi(LmiBlock::FromDense(
      Eigen::MatrixXd::Identity(2, 2),
      {Eigen::MatrixXd::Identity(2, 2), (Eigen::MatrixXd(2, 2) << 0, 1, 1, 0).finished()}, "unbounded"));
  return program;
}

}  // namespace gig
