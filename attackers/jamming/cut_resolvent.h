// The resolvent of a search node's Laplacian on 1⊥ at the pruning threshold,
// and the exact test of the branch and bound's last two links (docs/model.md
// §1a, bound 5). No eigen-solve beyond the one spectrum the resolvent is
// formed from: at 1,000 robots a node's spectrum costs about 0.4 s, a test
// here a few memory reads.
//
// For θ < μ₁, Z(θ) = Σᵢ qᵢqᵢᵀ/(μᵢ − θ), the inverse of L − θ on 1⊥. Cutting
// links P (B = [b_f], W = diag w_f, f ∈ P) keeps L_P − θ positive definite on
// 1⊥ iff I − M_P ≻ 0, M_P = W^½BᵀZBW^½, and then (Woodbury)
//   Z_P = Z + U (I − M_P)⁻¹ Uᵀ,   U = Z B W^½.
// Two more links g, h leave λ₂(L_P − w_g b_g b_gᵀ − w_h b_h b_hᵀ) > θ iff the
// 2 × 2 matrix M = [√(w_x w_y) b_xᵀ Z_P b_y] has λ_max(M) < 1.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/mas/model.h"
#include "spectral_bounds.h"

namespace gig::mas {

struct Resolvent {
  double theta = 0.0;
  Eigen::MatrixXd z;  // n × n, symmetric, Z(θ) (0 along 1)
};

// Z(θ) from a spectrum on 1⊥; requires θ < μ₁ (one n × n × (n − 1) product).
Resolvent ResolventAt(const ProjectedSpectrum& s, double theta);

// Z_P of the node reached from the resolvent's node by cutting `cut`.
class CutResolvent {
 public:
  CutResolvent(const Resolvent& base, const std::vector<Link>& links,
               const Eigen::VectorXd& weights, const std::vector<int>& cut);

  // Whether λ₂(L_P) > θ with room to spare: the least eigenvalue of I − M_P
  // is at least 1e-6 (else Z_P is ill-conditioned and the caller falls back).
  bool valid() const { return valid_; }
  double theta() const { return base_.theta; }
  // Z_P (e_a − e_b), into out (n entries).
  void Column(int a, int b, Eigen::VectorXd& out) const;
  // (e_a − e_b)ᵀ Z_P (e_a − e_b).
  double Quadratic(int a, int b) const;

 private:
  const Resolvent& base_;
  Eigen::MatrixXd u_;        // n × |P|, Z B W^½
  Eigen::MatrixXd inverse_;  // (I − M_P)⁻¹, |P| × |P|
  bool valid_ = true;
};

// λ_max([[p, m], [m, q]]) < 1, i.e. I minus that matrix positive definite.
inline bool PairStaysAbove(double p, double q, double m) {
  return p < 1.0 && q < 1.0 && (1.0 - p) * (1.0 - q) > m * m;
}

// λ_max([[p, m], [m, q]]).
double PairLargestEigenvalue(double p, double q, double m);

}  // namespace gig::mas
