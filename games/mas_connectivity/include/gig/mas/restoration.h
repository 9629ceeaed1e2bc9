// Exact feasibility restoration (the operator's `recovery: restore`): when
// robots are closer than their minimum distances (after spoofing or a
// failure, or from a bad start), the robots a player controls move as little
// as possible, Σ‖δᵢ‖², to positions where every pair involving one of them is
// again at least ρ apart — in exact distances, not the linearised ones of the
// operator's SDP — within the move limit:
//
//   minimise    Σᵢ ‖δᵢ‖²                       δᵢ ∈ ℝ² (x, y) per controlled robot
//   subject to  ‖(xᵢ + δᵢ) − (xⱼ + δⱼ)‖² ≥ ρᵢⱼ² (1 + kRestorationMargin)
//                   for every pair with a controlled robot (the pairs of
//                   operator_program.h: ρ_γ within a layer, ρ₁₂ across)
//               ‖δᵢ‖² ≤ dᵧ²
//
// Nonconvex (the distance constraints are reverse-convex); a local optimum is
// found by the NLP solver given (Ipopt), from δ = 0, with exact gradients and
// Hessians. The small margin keeps solvers that relax bounds (Ipopt by 1e-8,
// relative) from returning a point a hair closer than ρ.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "gig/mas/model.h"
#include "gig/nonlinear_program.h"
#include "gig/solver.h"

namespace gig::mas {

inline constexpr double kRestorationMargin = 1e-7;

struct RestorationProblem {
  const Model* model = nullptr;
  Eigen::MatrixXd positions;    // n×3, current
  std::vector<int> controlled;  // robots that may move
  double max_move = 0.2;        // dᵧ
};

struct RestorationProgram {
  NonlinearProgram program{1};               // variables: (x, y) of δ per controlled robot
  std::vector<std::pair<int, int>> pairs;    // robot pairs constrained, in constraint order
};

RestorationProgram BuildRestorationProgram(const RestorationProblem& problem);

// The largest shortfall ρᵢⱼ − ‖xᵢ − xⱼ‖ over the pairs with a controlled robot
// (≤ 0 when every such pair is far enough apart).
double MinDistanceShortfall(const Model& model, const Eigen::MatrixXd& positions,
                            const std::vector<int>& controlled);

struct Restoration {
  NonlinearResult solve;
  Eigen::MatrixXd displacement;  // m×3 (z = 0) for the controlled robots; zero unless usable
};

// Builds and solves the restoration program with `solver`.
Restoration Restore(const RestorationProblem& problem, NonlinearSolver& solver);

}  // namespace gig::mas
