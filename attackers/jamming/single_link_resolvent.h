// The resolvent (L − θ)⁺ on 1⊥ of an intact graph's Laplacian at a
// threshold θ < λ₂, formed without the spectrum of every eigenpair: the
// exact attacker's test of every single link (ψ = 1) from
// kSingleLinkResolventMinRobots robots on (docs/model.md §1a, bound 6).
//
// Link f = (a, b) of weight w leaves λ₂(L − w bbᵀ) > θ iff
// φ_f(θ) = w bᵀ(L − θ)⁺b < 1 (the secular function is increasing below μ₁).
// (L − θ)⁺ is read off the inverse of the positive definite
//   A = L − θI + ((θ + γ)/n)11ᵀ + γQQᵀ,
// Q the K least eigenvectors on 1⊥ (LowestOnOnesComplement), which lifts
// the eigenvalues near θ by γ so that A is well conditioned: for b ⊥ 1,
// bᵀ(L − θ)⁺b = bᵀ(A − γQQᵀ)⁻¹b = bᵀA⁻¹b + zᵀ(I/γ − QᵀA⁻¹Q)⁻¹z with
// z = QᵀA⁻¹b (Woodbury), exact whatever Q's rounding.
#pragma once

#include <Eigen/Dense>
#include <optional>

#include "spectral_bounds.h"

namespace gig::mas {

class SingleLinkResolvent {
 public:
  static constexpr int kMaxLifted = 8;  // eigenpairs in Q, at most


  // Nothing when Q has more than kMaxLifted columns, or A or I/γ − QᵀA⁻¹Q is
  // not positive definite (θ is not below
  // λ₂ by enough for this to be computed: the caller uses the spectrum).
  static std::optional<SingleLinkResolvent> At(const Eigen::MatrixXd& laplacian,
                                               const ProjectedSpectrum& lowest, double theta,
                                               double gamma);

  double theta() const { return theta_; }
  // bᵀ(L − θ)⁺b, b = e_a − e_b.
  double Quadratic(int a, int b) const;

 private:
  double theta_ = 0.0;
  Eigen::MatrixXd inverse_;  // A⁻¹, its lower triangle
  Eigen::MatrixXd y_;        // A⁻¹Q, n × K
  Eigen::MatrixXd g_lower_;  // the Cholesky factor of I/γ − QᵀA⁻¹Q, K × K
};

}  // namespace gig::mas
