// The neutral convex program that players build and solvers consume.
//
//   maximise    cᵀy
//   subject to  F0ₖ + Σᵢ yᵢ Fᵢₖ ⪰ 0             (affine symmetric LMI blocks)
//               ‖Aₖ y + bₖ‖₂ ≤ gₖᵀ y + hₖ         (second-order cones)
//               G y ≤ h                            (linear inequalities)
//               E y = f                            (linear equalities)
//
// y is free. Nothing here knows about robots or about any solver; a solver
// plugin translates this form into its own. Matrices are dense (Eigen): the
// problems gig builds are small and dense.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace gig {

// F0 + Σᵢ yᵢ Fᵢ ⪰ 0, all matrices symmetric of the same size.
struct LmiBlock {
  Eigen::MatrixXd constant;                 // F0
  std::vector<Eigen::MatrixXd> coefficients;  // Fᵢ, one per variable
  std::string label;                        // for diagnostics ("attack {3,7}")
};

// ‖A y + b‖₂ ≤ gᵀ y + h.
struct SecondOrderCone {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::VectorXd g;
  double h = 0.0;
  std::string label;
};

class ConvexProgram {
 public:
  explicit ConvexProgram(int num_variables);

  int num_variables() const { return num_variables_; }

  // Objective (maximised). Defaults to zero.
  Eigen::VectorXd& objective() { return objective_; }
  const Eigen::VectorXd& objective() const { return objective_; }

  // Each Add* checks dimensions and symmetry and throws SolverError if wrong.
  void AddLmi(LmiBlock block);
  void AddCone(SecondOrderCone cone);
  void AddInequality(const Eigen::RowVectorXd& g, double h);  // g y ≤ h
  void AddEquality(const Eigen::RowVectorXd& e, double f);    // e y = f

  const std::vector<LmiBlock>& lmis() const { return lmis_; }
  const std::vector<SecondOrderCone>& cones() const { return cones_; }
  const Eigen::MatrixXd& inequality_matrix() const { return g_; }
  const Eigen::VectorXd& inequality_rhs() const { return h_; }
  const Eigen::MatrixXd& equality_matrix() const { return e_; }
  const Eigen::VectorXd& equality_rhs() const { return f_; }

  // Largest violation of any constraint at y (0 when feasible): the minimum
  // eigenvalue deficit of LMIs, cone and linear residuals. For tests and checks.
  double MaxViolation(const Eigen::VectorXd& y) const;

 private:
  int num_variables_;
  Eigen::VectorXd objective_;
  std::vector<LmiBlock> lmis_;
  std::vector<SecondOrderCone> cones_;
  Eigen::MatrixXd g_;
  Eigen::VectorXd h_;
  Eigen::MatrixXd e_;
  Eigen::VectorXd f_;
};

}  // namespace gig
