#include "sparse_block_check.h"

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gig::sdp {

namespace {

double MaxAbs(const SparseMatrix& s) {
  double m = 0.0;
  for (Eigen::Index k = 0; k < s.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(s, k); it; ++it) m = std::max(m, std::abs(it.value()));
  return m;
}

SparseMatrix PlusIdentity(const SparseMatrix& s, double shift) {
  SparseMatrix identity(s.rows(), s.cols());
  identity.setIdentity();
  SparseMatrix out = s + shift * identity;
  out.makeCompressed();
  return out;
}

// Gershgorin's lower bound on λ_min(s).
double GershgorinLower(const SparseMatrix& s) {
  double lower = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < s.outerSize(); ++k) {
    double diagonal = 0.0, off = 0.0;
    for (SparseMatrix::InnerIterator it(s, k); it; ++it)
      if (it.row() == it.col())
        diagonal += it.value();
      else
        off += std::abs(it.value());
    lower = std::min(lower, diagonal - off);
  }
  return s.rows() == 0 ? 0.0 : lower;
}

using Factor = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>;

// x ↦ (M + γ11ᵀ)⁻¹x by Sherman–Morrison on M's factor: M⁻¹x − γw(1ᵀM⁻¹x)/(1 + γ1ᵀw), w = M⁻¹1.
class ShiftedInverse {
 public:
  using Scalar = double;
  ShiftedInverse(const Factor& factor, double gamma, Eigen::Index n)
      : factor_(factor), gamma_(gamma), n_(n) {
    w_ = factor_.solve(Eigen::VectorXd::Ones(n));
    denominator_ = 1.0 + gamma_ * w_.sum();
  }
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y(y_out, n_);
    y = factor_.solve(x);
    y -= (gamma_ * y.sum() / denominator_) * w_;
  }

 private:
  const Factor& factor_;
  double gamma_;
  Eigen::Index n_;
  Eigen::VectorXd w_;
  double denominator_ = 1.0;
};

}  // namespace

std::optional<SparseRankOneBlock> SplitSparseRankOne(const LmiBlock& block, double max_density) {
  const Eigen::MatrixXd& f0 = block.constant;
  const Eigen::Index n = f0.rows();
  if (n < 2) return std::nullopt;
  std::vector<double> column(f0.col(0).data() + 1, f0.col(0).data() + n);
  std::sort(column.begin(), column.end());
  double gamma = column.front();
  size_t best = 0;
  for (size_t i = 0; i < column.size();) {
    size_t j = i;
    while (j < column.size() && column[j] == column[i]) ++j;
    if (j - i > best) best = j - i, gamma = column[i];
    i = j;
  }
  if (!(gamma >= 0.0) || !std::isfinite(gamma)) return std::nullopt;
  const double limit = max_density * static_cast<double>(n) * static_cast<double>(n);
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double v = f0(i, j) - gamma;  // exactly 0 where F0 is γ
      if (v == 0.0) continue;
      if (!std::isfinite(v) || static_cast<double>(entries.size()) >= limit) return std::nullopt;
      entries.emplace_back(i, j, v);
    }
  SparseRankOneBlock split;
  split.gamma = gamma;
  split.base.resize(n, n);
  split.base.setFromTriplets(entries.begin(), entries.end());
  return split;
}

SparseMatrix SparsePartAt(const SparseRankOneBlock& split, const LmiBlock& block,
                          const Eigen::VectorXd& y) {
  // One pass over every term's entries: adding the few-entry Fᵢ one by one
  // would rebuild the whole matrix per variable.
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(split.base.nonZeros()));
  for (Eigen::Index k = 0; k < split.base.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(split.base, k); it; ++it)
      entries.emplace_back(it.row(), it.col(), it.value());
  for (size_t i = 0; i < block.coefficients.size(); ++i) {
    const double yi = y(static_cast<Eigen::Index>(i));
    if (yi == 0.0) continue;
    const SparseMatrix& f = block.coefficients[i];
    for (Eigen::Index k = 0; k < f.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(f, k); it; ++it)
        entries.emplace_back(it.row(), it.col(), yi * it.value());
  }
  SparseMatrix s(split.base.rows(), split.base.cols());
  s.setFromTriplets(entries.begin(), entries.end());
  s.prune(0.0);
  return s;
}

std::optional<bool> HoldsAbove(const SparseMatrix& s, double gamma, double eps) {
  const Eigen::Index n = s.rows();
  const SparseMatrix k = PlusIdentity(s, eps);
  const double scale = std::max(1.0, MaxAbs(k));
  Factor factor(k);
  if (factor.info() != Eigen::Success) return std::nullopt;
  const Eigen::VectorXd d = factor.vectorD();
  // A pivot near zero: its sign, and the inertia, are not to be trusted.
  if (!d.allFinite() || d.cwiseAbs().minCoeff() <= 1e-10 * scale) return std::nullopt;
  // Without pivoting the factorisation may have grown: check that it solves.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd z = factor.solve(ones);
  const double backward = (k * z - ones).norm() / (scale * z.norm() + ones.norm());
  if (!z.allFinite() || !(backward <= 1e-10))
    return std::nullopt;
  const long negative = (d.array() < 0.0).count();
  if (gamma == 0.0) return negative == 0;
  // Inertia of [[K, 1], [1ᵀ, −1/γ]] two ways: neg(K + γ11ᵀ) = neg(K) − 1 +
  // [1 + γ1ᵀK⁻¹1 > 0] (docs/model.md §2b).
  const double bordered = 1.0 + gamma * z.sum();
  if (std::abs(bordered) <= 1e-9 * (1.0 + gamma * z.cwiseAbs().sum())) return std::nullopt;
  const long negative_total = negative - 1 + (bordered > 0.0 ? 1 : 0);
  return negative_total == 0;
}

std::optional<Eigenpairs> LowestSparseEigenpairs(const SparseMatrix& s, double gamma, int q) {
  const Eigen::Index n = s.rows();
  q = std::clamp(q, 1, static_cast<int>(n));
  if (2 * q + 2 > n) return std::nullopt;  // no room for a Krylov space
  const double scale = std::max(1.0, MaxAbs(s));
  // σ below λ_min(S) (γ ≥ 0: below λ_min(F) too), so S − σI and F − σI are
  // positive definite; the margin keeps them well conditioned.
  const double sigma = GershgorinLower(s) - 1e-3 * scale;
  Factor factor(PlusIdentity(s, -sigma));
  if (factor.info() != Eigen::Success) return std::nullopt;
  ShiftedInverse op(factor, gamma, n);
  const int ncv = static_cast<int>(std::min<Eigen::Index>(n, std::max(2 * q + 1, q + 20)));
  Spectra::SymEigsSolver<ShiftedInverse> eigs(op, q, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-12, Spectra::SortRule::LargestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) return std::nullopt;
  Eigenpairs out;
  out.values = sigma + 1.0 / eigs.eigenvalues().array();  // ν descending: λ ascending
  out.vectors = eigs.eigenvectors();
  if (!out.values.allFinite() || !out.vectors.allFinite()) return std::nullopt;
  return out;
}

}  // namespace gig::sdp
