// The small-block method's Schur complement M = D + CᵀC solved without
// forming M, for programs whose dense part has low rank: the restricted
// LMIs' rows C (r = Σ side² of them, each Ãⱼ = L_S⁻¹ Fⱼ L_X laid out over the
// variables) and a sparse rest D (the move-limit cones' 2 × 2 parts, linear
// rows), with r well below the m variables. Forming M costs m²r + m³/3 flops
// per iteration; this costs about r²m + r³/3 (docs/model.md §2b).
//
// With S the variables that D has a diagonal entry for and T the others
// (the LMIs' own variables, such as the restricted program's α):
//   K = I + C_S D_SS⁻¹ C_Sᵀ,  E = C_Tᵀ K⁻¹ C_T,
// and M Δz = h is solved through them (derivation in low_rank_schur.cpp).
// Each solution is checked by its residual, computed with M as D + CᵀC,
// and refined; one that stays above the tolerance is refused, and the caller
// forms M instead.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <memory>
#include <optional>
#include <vector>

#include "gig/convex_program.h"

namespace gig::sdp {

class LowRankSchur {
 public:
  // d: m × m, symmetric, both triangles stored; c: r × m. Null when D_SS
  // is not positive definite, a variable without a diagonal entry in D has
  // an entry elsewhere in it, K's condition number (estimated from its
  // Cholesky factor's diagonal) exceeds kMaxConditionOfK, or E is not
  // positive definite.
  static std::unique_ptr<LowRankSchur> Factor(const SparseMatrix& d, Eigen::MatrixXd c);

  // Δz with M Δz = h to a componentwise backward error of kTolerance
  // (each |h − MΔz|ᵢ ≤ kTolerance·(|D||Δz| + |C|ᵀ|C||Δz| + |h|)ᵢ), after at
  // most three refinements; nothing when it is not reached.
  std::optional<Eigen::VectorXd> Solve(const Eigen::VectorXd& h) const;

 private:
  Eigen::VectorXd SolveOnce(const Eigen::VectorXd& h) const;
  Eigen::VectorXd Product(const Eigen::VectorXd& v) const;  // (D + CᵀC) v

  SparseMatrix d_;
  Eigen::MatrixXd c_;               // r × m
  std::vector<int> s_, t_;          // the variables of S and of T, ascending
  Eigen::MatrixXd c_s_, c_t_;       // C's columns of S and of T
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower> d_ss_;
  Eigen::MatrixXd k_;               // K's lower Cholesky factor (LAPACK's layout)
  Eigen::MatrixXd k_inverse_c_t_;   // K⁻¹ C_T
  Eigen::LLT<Eigen::MatrixXd> e_;   // E = C_Tᵀ K⁻¹ C_T
  SparseMatrix d_abs_;              // |D|
  Eigen::MatrixXd c_abs_;           // |C|
  static constexpr double kTolerance = 1e-12;
  // Measured on random programs of the restricted shape: the solution's
  // distance from the formed M's grows about as 1e-16·cond(K); at 1e7 it is
  // below 1e-7 relative, and beyond 1e10 a solve could stall.
  static constexpr double kMaxConditionOfK = 1e7;
};

}  // namespace gig::sdp
