// The layer operator's robust best response as a neutral convex program: the
// paper's problem Q̄ᵧᵏ (eq. ap2), linearised around the current positions.
//
// Variables y = [α, t]: the robots the player controls move in (x, y) by
// δ = N t, where N is a basis of the moves the formulation allows:
//   - "linearized": every (x, y) move (N = I);
//   - "paper": the moves that keep the EDM constraint −C Z′ C ⪰ 0 feasible.
//     With Z′ affine in δ, −C Z′ C = 2(X̃X̃ᵀ + D̃X̃ᵀ + X̃D̃ᵀ) (X̃ = CX, D̃ = CΔ),
//     which is PSD only if (I − UUᵀ) D̃ W = 0 for the thin SVD X̃ = U S Wᵀ;
//     N spans that null space, and the LMI reduces exactly to the r×r block
//     I + S⁻¹K + KᵀS⁻¹ ⪰ 0 with K = Uᵀ D̃ W (facial reduction: the raw n×n
//     LMI has no interior, this one does).
// Constraints, all in y:
//   Vᵀ Lᵉ(δ) V − α I ⪰ 0 for every anticipated attack e (V: orthonormal basis
//     of 1⊥, so the LMI is not singular along 1), Lᵉ with linearised weights
//     w′ = w + f′(Z)(Z′ − Z), Z′ᵢⱼ = Zᵢⱼ + 2(δᵢ − δⱼ)ᵀ(xᵢ − xⱼ);
//   Z′ᵢⱼ ≥ ρ² for every pair with a controlled robot (ρ_γ within a layer,
//     ρ₁₂ across layers); a pair already closer than ρ (a realised attack
//     pushed it there) gets Z′ᵢⱼ ≥ Zᵢⱼ instead, "no closer than now", so that
//     staying is always feasible; the usual bound returns once it holds;
//   ‖δᵢ‖ ≤ dᵧ for every controlled robot (a second-order cone).
// The network is the state's (network.h): removed links (jammed, or of a lost
// robot) contribute nothing, and lost robots are left out of the LMIs (V spans
// 1⊥ over the robots still there), of the EDM constraint and of the distances.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/convex_program.h"
#include "gig/mas/model.h"

namespace gig::mas {

enum class Formulation { kPaper, kLinearized };

struct OperatorProblem {
  const Model* model = nullptr;
  Eigen::MatrixXd positions;               // n×3, current
  std::vector<int> controlled;             // robots this player moves
  double max_move = 0.2;                   // dᵧ
  Formulation formulation = Formulation::kPaper;
  std::vector<std::vector<int>> attacks;   // link sets anticipated; {} = none
  std::vector<bool> removed_links;         // per model link; empty = none removed
  std::vector<int> alive;                  // robots in the network; empty = all
};

// The feasible move space of the paper formulation and its reduced EDM LMI.
struct EdmReduction {
  Eigen::MatrixXd basis;                 // 2m × p, columns orthonormal
  int rank = 0;                          // r = rank of the centred positions
  std::vector<Eigen::MatrixXd> lmi_terms;  // r×r coefficient of each t_k
};

// Computes the facial reduction of −C Z′ C ⪰ 0 at `positions` for moves of
// `controlled` in (x, y).
EdmReduction ReduceEdm(const Eigen::MatrixXd& positions, const std::vector<int>& controlled);

// The full n×n matrix −C Z′(δ) C for a given displacement (n×3), for checks.
Eigen::MatrixXd EdmMatrix(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& displacement);

struct OperatorProgram {
  ConvexProgram program{1};
  Eigen::MatrixXd basis;  // 2m × p; δ (x, y per controlled robot) = basis · t
  int attack_blocks = 0;  // LMI blocks for anticipated attacks
};

OperatorProgram BuildOperatorProgram(const OperatorProblem& problem);

// The m×3 displacement of the controlled robots for solver variables y.
Eigen::MatrixXd DisplacementFromSolution(const OperatorProgram& built, const Eigen::VectorXd& y);

// The linearised weights (w′) of every link for a displacement of the
// controlled robots (m×3), and the linearised squared distance of a pair.
Eigen::VectorXd LinearisedWeights(const Model& model, const Eigen::MatrixXd& positions,
                                  const Eigen::MatrixXd& full_displacement);

// Orthonormal basis of 1⊥ in ℝⁿ (n × n−1).
Eigen::MatrixXd OrthogonalComplementOfOnes(int n);

}  // namespace gig::mas
