// M = D + CᵀC with D zero on T's rows and columns. With w = CΔz the system
// M Δz = h is  D Δz + Cᵀw = h,  CΔz − w = 0.  Eliminating Δz_S =
// D_SS⁻¹(h_S − C_Sᵀw) leaves
//   K w − C_T Δz_T = C_S D_SS⁻¹ h_S,   C_Tᵀ w = h_T,
// so Δz_T = E⁻¹(h_T − C_Tᵀ K⁻¹ a) with a = C_S D_SS⁻¹ h_S, then
// w = K⁻¹(a + C_T Δz_T) and Δz_S = D_SS⁻¹(h_S − C_Sᵀ w).
#include "low_rank_schur.h"

#include <algorithm>
#include <cmath>
#include <utility>

extern "C" void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k,
                       const double* alpha, const double* a, const int* lda, const double* beta,
                       double* c, const int* ldc);
extern "C" void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
extern "C" void dpotrs_(const char* uplo, const int* n, const int* nrhs, const double* a,
                        const int* lda, double* b, const int* ldb, int* info);

namespace gig::sdp {

std::unique_ptr<LowRankSchur> LowRankSchur::Factor(const SparseMatrix& d, Eigen::MatrixXd c) {
  const int m = static_cast<int>(d.rows());
  const int r = static_cast<int>(c.rows());
  auto owned = std::make_unique<LowRankSchur>();
  LowRankSchur& out = *owned;
  std::vector<int> position(m, -1);  // in S
  const Eigen::VectorXd diagonal = d.diagonal();
  for (int j = 0; j < m; ++j) {
    if (diagonal(j) > 0.0) {
      position[j] = static_cast<int>(out.s_.size());
      out.s_.push_back(j);
    } else {
      out.t_.push_back(j);
    }
  }
  // D_SS; an entry in a row of T (whose diagonal is not positive) means D
  // is not of this form.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(d.nonZeros());
  for (int col = 0; col < m; ++col)
    for (SparseMatrix::InnerIterator it(d, col); it; ++it) {
      if (it.value() == 0.0) continue;
      const int i = position[it.row()], j = position[col];
      if (i < 0 || j < 0) return nullptr;
      entries.emplace_back(i, j, it.value());
    }
  const int ns = static_cast<int>(out.s_.size()), nt = static_cast<int>(out.t_.size());
  SparseMatrix d_ss(ns, ns);
  d_ss.setFromTriplets(entries.begin(), entries.end());
  out.d_ss_.compute(d_ss);
  if (out.d_ss_.info() != Eigen::Success) return nullptr;

  out.c_s_.resize(r, ns);
  for (int k = 0; k < ns; ++k) out.c_s_.col(k) = c.col(out.s_[k]);
  out.c_t_.resize(r, nt);
  for (int k = 0; k < nt; ++k) out.c_t_.col(k) = c.col(out.t_[k]);

  // K = I + YᵀY with Y = L⁻¹P C_Sᵀ (D_SS = PᵀLLᵀP).
  Eigen::MatrixXd y = out.d_ss_.permutationP() * out.c_s_.transpose();
  out.d_ss_.matrixL().solveInPlace(y);
  out.k_ = Eigen::MatrixXd::Identity(r, r);
  if (r > 0) {
    const double one = 1.0;
    const int rows = std::max(1, ns);
    if (ns > 0) dsyrk_("L", "T", &r, &ns, &one, y.data(), &rows, &one, out.k_.data(), &r);
    int info = 0;
    dpotrf_("L", &r, out.k_.data(), &r, &info);
    if (info != 0) return nullptr;
    // K's condition number, estimated from its factor's diagonal: past
    // kMaxConditionOfK the solution through K parts from the formed M's
    // by more than the interior-point method tolerates.
    const Eigen::VectorXd diagonal_of_factor = out.k_.diagonal().cwiseAbs();
    const double ratio = diagonal_of_factor.maxCoeff() / diagonal_of_factor.minCoeff();
    if (!(ratio * ratio <= kMaxConditionOfK)) return nullptr;
  }
  if (nt > 0) {
    out.k_inverse_c_t_ = out.c_t_;
    if (r > 0) {
      int info = 0;
      dpotrs_("L", &r, &nt, out.k_.data(), &r, out.k_inverse_c_t_.data(), &r, &info);
    }
    out.e_.compute(out.c_t_.transpose() * out.k_inverse_c_t_);
    if (out.e_.info() != Eigen::Success) return nullptr;
  }
  out.d_ = d;
  out.d_abs_ = d.cwiseAbs();
  out.c_abs_ = c.cwiseAbs();
  out.c_ = std::move(c);
  return owned;
}

Eigen::VectorXd LowRankSchur::SolveOnce(const Eigen::VectorXd& h) const {
  const int r = static_cast<int>(c_.rows());
  Eigen::VectorXd h_s(s_.size()), h_t(t_.size());
  for (size_t k = 0; k < s_.size(); ++k) h_s(k) = h(s_[k]);
  for (size_t k = 0; k < t_.size(); ++k) h_t(k) = h(t_[k]);
  const Eigen::VectorXd g = d_ss_.solve(h_s);
  const Eigen::VectorXd a = c_s_ * g;
  auto solve_k = [&](Eigen::VectorXd v) {
    if (r > 0) {
      const int one = 1;
      int info = 0;
      dpotrs_("L", &r, &one, k_.data(), &r, v.data(), &r, &info);
    }
    return v;
  };
  Eigen::VectorXd w;
  Eigen::VectorXd dz_t;
  if (!t_.empty()) {
    dz_t = e_.solve(h_t - k_inverse_c_t_.transpose() * a);
    w = solve_k(a + c_t_ * dz_t);
  } else {
    w = solve_k(a);
  }
  const Eigen::VectorXd dz_s = d_ss_.solve(h_s - c_s_.transpose() * w);
  Eigen::VectorXd dz(h.size());
  for (size_t k = 0; k < s_.size(); ++k) dz(s_[k]) = dz_s(k);
  for (size_t k = 0; k < t_.size(); ++k) dz(t_[k]) = dz_t(k);
  return dz;
}

Eigen::VectorXd LowRankSchur::Product(const Eigen::VectorXd& v) const {
  return d_ * v + c_.transpose() * (c_ * v);
}

std::optional<Eigen::VectorXd> LowRankSchur::Solve(const Eigen::VectorXd& h) const {
  Eigen::VectorXd dz = SolveOnce(h);
  for (int refinement = 0;; ++refinement) {
    if (!dz.allFinite()) return std::nullopt;
    const Eigen::VectorXd residual = h - Product(dz);
    // Componentwise: |h − MΔz| ≤ tol·(|D||Δz| + |C|ᵀ|C||Δz| + |h|), row by
    // row, so that the rows of small entries are solved as well as the rest.
    const Eigen::VectorXd a = dz.cwiseAbs();
    const Eigen::VectorXd scale =
        d_abs_ * a + c_abs_.transpose() * (c_abs_ * a) + h.cwiseAbs();
    double omega = 0.0;
    for (Eigen::Index i = 0; i < h.size(); ++i)
      if (scale(i) > 0.0) omega = std::max(omega, std::abs(residual(i)) / scale(i));
      else if (residual(i) != 0.0) omega = 1.0;
    if (omega <= kTolerance) return dz;
    if (refinement == 3) return std::nullopt;
    dz += SolveOnce(residual);
  }
}

}  // namespace gig::sdp
