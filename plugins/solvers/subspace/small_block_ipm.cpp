// The interior-point method of small_block_ipm.h. Notation: the program's
// slack S(z) = F0 + Σⱼ zⱼFⱼ per block, the dual matrix X, the residuals
//   p = −c − 𝒜(X)            (𝒜(X)ⱼ = Σ_b ⟨F_bⱼ, X_b⟩; primal of X)
//   R = F0 + Σⱼ zⱼFⱼ − S      (dual of X: S a slack of z)
// and the HKM Newton step for XS = μI:
//   ΔS = R + Σᵢ Δzᵢ Fᵢ,  ΔX = sym(μS⁻¹ − X − (X ΔS + K) S⁻¹),
//   M Δz = 𝒜(μS⁻¹ − X − (X R + K) S⁻¹) − p,  Mⱼᵢ = tr(Fⱼ X Fᵢ S⁻¹),
// K = 0 in the predictor and ΔX_aff ΔS_aff in the corrector.
#include "small_block_ipm.h"
#include "small_block_method.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "block_form.h"
#include "gig/native_lock.h"
#include "low_rank_schur.h"
#include "gig/single_threaded_blas.h"

// The dense kernels that dominate a solve, from the system's BLAS and
// LAPACK (vectorised for the machine, unlike code built for any x86-64).
extern "C" void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k,
                       const double* alpha, const double* a, const int* lda, const double* beta,
                       double* c, const int* ldc);
extern "C" void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag,
                       const int* m, const int* n, const double* alpha, const double* a, const int* lda,
                       double* b, const int* ldb);
extern "C" void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag,
                       const int* m, const int* n, const double* alpha, const double* a, const int* lda,
                       double* b, const int* ldb);
extern "C" void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
extern "C" void dpotrs_(const char* uplo, const int* n, const int* nrhs, const double* a,
                        const int* lda, double* b, const int* ldb, int* info);

namespace gig::sdp {

namespace {

using MatrixBlock = SmallBlockMatrix;
using DiagonalBlock = SmallBlockDiagonal;
using Problem = SmallBlockProblem;

// Iterates and steps: one dense matrix per matrix block, one vector per
// diagonal block.
struct Point {
  std::vector<Eigen::MatrixXd> mat;
  std::vector<Eigen::VectorXd> diag;
};

Point Zero(const Problem& p) {
  Point out;
  for (const auto& b : p.matrices) out.mat.push_back(Eigen::MatrixXd::Zero(b.side, b.side));
  for (const auto& d : p.diagonals) out.diag.push_back(Eigen::VectorXd::Zero(d.constant.size()));
  return out;
}

double Inner(const Point& a, const Point& b) {
  double s = 0.0;
  for (size_t k = 0; k < a.mat.size(); ++k) s += a.mat[k].cwiseProduct(b.mat[k]).sum();
  for (size_t k = 0; k < a.diag.size(); ++k) s += a.diag[k].dot(b.diag[k]);
  return s;
}

// ⟨F0, X⟩ over every block.
double ConstantInner(const Problem& p, const Point& x) {
  double s = 0.0;
  for (size_t k = 0; k < p.matrices.size(); ++k) s += p.matrices[k].constant.cwiseProduct(x.mat[k]).sum();
  for (size_t k = 0; k < p.diagonals.size(); ++k) s += p.diagonals[k].constant.dot(x.diag[k]);
  return s;
}

// F0 + Σ zⱼFⱼ (with_constant) or Σ zⱼFⱼ.
Point Slack(const Problem& p, const Eigen::VectorXd& z, bool with_constant) {
  Point out;
  for (const auto& b : p.matrices) {
    Eigen::MatrixXd s = with_constant ? b.constant : Eigen::MatrixXd::Zero(b.side, b.side);
    for (size_t t = 0; t < b.variables.size(); ++t) s += z(b.variables[t]) * b.coefficients[t];
    out.mat.push_back(std::move(s));
  }
  for (const auto& d : p.diagonals) {
    Eigen::VectorXd s = d.g * z;
    if (with_constant) s += d.constant;
    out.diag.push_back(std::move(s));
  }
  return out;
}

// 𝒜(X)ⱼ = Σ_b ⟨F_bⱼ, X_b⟩.
Eigen::VectorXd Apply(const Problem& p, const Point& x) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(p.m);
  for (size_t k = 0; k < p.matrices.size(); ++k) {
    const auto& b = p.matrices[k];
    for (size_t t = 0; t < b.variables.size(); ++t)
      out(b.variables[t]) += b.coefficients[t].cwiseProduct(x.mat[k]).sum();
  }
  for (size_t k = 0; k < p.diagonals.size(); ++k) out += p.diagonals[k].g.transpose() * x.diag[k];
  return out;
}

// The per-block kernels below take a block's matrices as Eigen matrices of
// side N: 3 for the 3 × 3 blocks that each cone of two variables is (a
// network's move limits: hundreds per program), whose fixed-size arithmetic
// needs no heap, and Eigen::Dynamic for any other side.
template <int N>
using Square = Eigen::Matrix<double, N, N>;

template <int N>
Eigen::Map<const Square<N>> View(const Eigen::MatrixXd& m) {
  return Eigen::Map<const Square<N>>(m.data(), m.rows(), m.cols());
}

// Calls kernel.template operator()<N>() with N = 3 for side 3, else Dynamic.
template <typename Kernel>
decltype(auto) BySide(Eigen::Index side, Kernel&& kernel) {
  if (side == 3) return kernel.template operator()<3>();
  return kernel.template operator()<Eigen::Dynamic>();
}

// The largest step a ≤ 1/0 (∞ as a large number) keeping v + a·dv ⪰ 0,
// from the lower Cholesky factor of v (matrix blocks).
double MaxStep(const Eigen::MatrixXd& chol_lower, const Eigen::MatrixXd& dv) {
  return BySide(dv.rows(), [&]<int N>() {
    const auto l = View<N>(chol_lower).template triangularView<Eigen::Lower>();
    Square<N> w = l.solve(View<N>(dv));
    w = l.solve(w.transpose()).eval();  // L⁻¹ dv L⁻ᵀ
    w = 0.5 * (w + w.transpose());
    // A 3 × 3 block's least eigenvalue in closed form (the cubic's
    // trigonometric roots; Eigen's computeDirect): its iterative QR was a
    // tenth of a solve. Its rounding moves the step a little, and a step
    // that leaves the cone by it is halved (StepInside).
    double lowest;
    if constexpr (N == 3) {
      Eigen::SelfAdjointEigenSolver<Square<3>> eig;
      eig.computeDirect(w, Eigen::EigenvaluesOnly);
      lowest = eig.eigenvalues()(0);
    } else {
      lowest = Eigen::SelfAdjointEigenSolver<Square<N>>(w, Eigen::EigenvaluesOnly).eigenvalues()(0);
    }
    return lowest < 0.0 ? -1.0 / lowest : std::numeric_limits<double>::infinity();
  });
}

double MaxStep(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double a = std::numeric_limits<double>::infinity();
  for (Eigen::Index e = 0; e < v.size(); ++e)
    if (dv(e) < 0.0) a = std::min(a, -v(e) / dv(e));
  return a;
}

struct Factors {
  std::vector<Eigen::MatrixXd> chol_x, chol_s, s_inverse;
  bool ok = true;
};

// The lower Cholesky factors of v's matrix blocks into `chol`, and their
// inverses into `inverse` when given; false when a matrix block is not
// positive definite or a diagonal entry not positive.
bool FactorBlocks(const Point& v, std::vector<Eigen::MatrixXd>& chol, std::vector<Eigen::MatrixXd>* inverse) {
  chol.clear();
  if (inverse) inverse->clear();
  for (const auto& m : v.mat) {
    const bool ok = BySide(m.rows(), [&]<int N>() {
      Eigen::LLT<Square<N>> l(View<N>(m));
      if (l.info() != Eigen::Success) return false;
      chol.emplace_back(Square<N>(l.matrixL()));
      if (inverse) inverse->emplace_back(Square<N>(l.solve(Square<N>::Identity(m.rows(), m.cols()))));
      return true;
    });
    if (!ok) return false;
  }
  for (const auto& d : v.diag)
    if ((d.array() <= 0.0).any()) return false;
  return true;
}

// X's factors (FactorX), or S's and S⁻¹ (FactorS).
bool FactorX(const Point& x, Factors& f) { return FactorBlocks(x, f.chol_x, nullptr); }
bool FactorS(const Point& s, Factors& f) { return FactorBlocks(s, f.chol_s, &f.s_inverse); }

// Column t: vec(L_S⁻¹ F_t L_X), from each coefficient.
Eigen::MatrixXd Columns(const MatrixBlock& b, const Eigen::MatrixXd& chol_x, const Eigen::MatrixXd& chol_s) {
  const Eigen::Index n = b.side;
  Eigen::MatrixXd columns(n * n, static_cast<Eigen::Index>(b.variables.size()));
  BySide(n, [&]<int N>() {
    const auto ls = View<N>(chol_s).template triangularView<Eigen::Lower>();
    const auto lx = View<N>(chol_x).template triangularView<Eigen::Lower>();
    for (size_t t = 0; t < b.variables.size(); ++t) {
      const Square<N> a = ls.solve(View<N>(b.coefficients[t]) * lx);
      columns.col(static_cast<Eigen::Index>(t)) = Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
    }
  });
  return columns;
}

// The same columns from the stacked coefficients: W = [F₁; F₂; …]·L_X in one
// product, its blocks laid side by side, then L_S⁻¹[F₁L_X, F₂L_X, …] in one
// triangular solve; the blocks side by side are the columns' memory.
Eigen::MatrixXd StackedColumns(const MatrixBlock& b, const Eigen::MatrixXd& chol_x,
                               const Eigen::MatrixXd& chol_s) {
  const int n = b.side, q = static_cast<int>(b.variables.size()), rows = n * q;
  const double one = 1.0;
  Eigen::MatrixXd w = b.stacked;
  dtrmm_("R", "L", "N", "N", &rows, &n, &one, chol_x.data(), &n, w.data(), &rows);
  Eigen::MatrixXd columns(static_cast<Eigen::Index>(n) * n, q);
  Eigen::Map<Eigen::MatrixXd> side_by_side(columns.data(), n, rows);
  for (int t = 0; t < q; ++t) side_by_side.middleCols(t * n, n) = w.middleRows(t * n, n);
  dtrsm_("L", "L", "N", "N", &n, &rows, &one, chol_s.data(), &n, columns.data(), &n);
  return columns;
}

// A diagonal block's part of M: Gᵀ diag(x/s) G (both triangles).
SparseMatrix DiagonalPart(const DiagonalBlock& d, const Eigen::VectorXd& x, const Eigen::VectorXd& s) {
  const Eigen::VectorXd w = x.cwiseQuotient(s);
  const SparseMatrix weighted = w.asDiagonal() * d.g;
  return d.g.transpose() * weighted;
}

// Mⱼᵢ = Σ_b tr(Fⱼ X Fᵢ S⁻¹) = Σ_b ⟨L_S⁻¹ Fⱼ L_X, L_S⁻¹ Fᵢ L_X⟩: its lower
// triangle only, all that the Cholesky factorisation (dpotrf "L") reads.
Eigen::MatrixXd Schur(const Problem& p, const Point& x, const Point& s, const Factors& f) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(p.m, p.m);
  for (size_t k = 0; k < p.matrices.size(); ++k) {
    const auto& b = p.matrices[k];
    const int n = b.side, q = static_cast<int>(b.variables.size());
    if (q == 0) continue;
    const Eigen::MatrixXd columns = b.stacked.size() > 0 ? StackedColumns(b, f.chol_x[k], f.chol_s[k])
                                                          : Columns(b, f.chol_x[k], f.chol_s[k]);
    // The lower triangle of columnsᵀ · columns: by BLAS for a block that
    // many variables enter; for a few (a cone's two) the call would cost
    // more than the product.
    Eigen::MatrixXd block(q, q);
    if (b.stacked.size() > 0) {
      const int rows = n * n;
      const double one = 1.0, zero = 0.0;
      dsyrk_("L", "T", &q, &rows, &one, columns.data(), &rows, &zero, block.data(), &q);
    } else {
      block.noalias() = columns.transpose() * columns;
    }
    // The variables ascend, so (t ≥ u) lands in the lower triangle.
    for (int u = 0; u < q; ++u)
      for (int t = u; t < q; ++t) m(b.variables[t], b.variables[u]) += block(t, u);
  }
  for (size_t k = 0; k < p.diagonals.size(); ++k) {
    const SparseMatrix product = DiagonalPart(p.diagonals[k], x.diag[k], s.diag[k]);
    for (Eigen::Index col = 0; col < product.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(product, col); it; ++it)
        if (it.row() >= col) m(it.row(), col) += it.value();
  }
  return m;
}

// The Cholesky factor of the Schur complement (LAPACK).
class SchurFactor {
 public:
  explicit SchurFactor(Eigen::MatrixXd m) : l_(std::move(m)) {
    const int n = static_cast<int>(l_.rows());
    int info = 0;
    dpotrf_("L", &n, l_.data(), &n, &info);
    ok_ = info == 0;
  }
  bool ok() const { return ok_; }
  Eigen::VectorXd solve(Eigen::VectorXd b) const {
    const int n = static_cast<int>(l_.rows()), one = 1;
    int info = 0;
    dpotrs_("L", &n, &one, l_.data(), &n, b.data(), &n, &info);
    return b;
  }

 private:
  Eigen::MatrixXd l_;
  bool ok_ = false;
};

// Rows of the dense part of M: side² per restricted (stacked) block.
int DenseRows(const Problem& p) {
  int r = 0;
  for (const auto& b : p.matrices)
    if (b.stacked.size() > 0 && !b.variables.empty()) r += b.side * b.side;
  return r;
}

// From this many variables on, and with the dense part's rows at most 3/4 of
// them, M is solved as D + CᵀC (low_rank_schur.h) by default: below, forming
// it costs little, and the programs of the tests and paper-sized runs keep
// their arithmetic.
constexpr int kLowRankMinVariables = 64;

bool UseLowRank(const Problem& p, const SmallBlockOptions& options) {
  switch (options.schur) {
    case SchurMethod::kDense: return false;
    case SchurMethod::kLowRank: return true;
    case SchurMethod::kAuto: break;
  }
  const int r = DenseRows(p);
  return p.m >= kLowRankMinVariables && r > 0 && 4 * r <= 3 * p.m;
}

// M as D + CᵀC: C's rows are the restricted blocks' columns Ãⱼ laid over
// the variables, D (both triangles) the other blocks' parts, summed.
std::unique_ptr<LowRankSchur> LowRankSchurAt(const Problem& p, const Point& x, const Point& s,
                                           const Factors& f) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(DenseRows(p), p.m);
  std::vector<Eigen::Triplet<double>> entries;
  int row = 0;
  for (size_t k = 0; k < p.matrices.size(); ++k) {
    const auto& b = p.matrices[k];
    const int n = b.side, q = static_cast<int>(b.variables.size());
    if (q == 0) continue;
    if (b.stacked.size() > 0) {
      const Eigen::MatrixXd columns = StackedColumns(b, f.chol_x[k], f.chol_s[k]);
      for (int t = 0; t < q; ++t) c.col(b.variables[t]).segment(row, n * n) = columns.col(t);
      row += n * n;
      continue;
    }
    const Eigen::MatrixXd columns = Columns(b, f.chol_x[k], f.chol_s[k]);
    const Eigen::MatrixXd block = columns.transpose() * columns;
    for (int u = 0; u < q; ++u)
      for (int t = 0; t < q; ++t) entries.emplace_back(b.variables[t], b.variables[u], block(t, u));
  }
  for (size_t k = 0; k < p.diagonals.size(); ++k) {
    const SparseMatrix product = DiagonalPart(p.diagonals[k], x.diag[k], s.diag[k]);
    for (Eigen::Index col = 0; col < product.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(product, col); it; ++it)
        entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(col), it.value());
  }
  SparseMatrix d(p.m, p.m);
  d.setFromTriplets(entries.begin(), entries.end());
  return LowRankSchur::Factor(d, std::move(c));
}

// Solves M Δz = h for one iteration: by LowRankSchur while *low_rank, else
// by the Cholesky factor of the formed M. A refused factorisation or
// solution (K too ill-conditioned, as it becomes near the optimum) clears
// *low_rank: the formed M for the rest of the solve.
class SchurSystem {
 public:
  SchurSystem(const Problem& p, const Point& x, const Point& s, const Factors& f, bool* low_rank)
      : p_(p), x_(x), s_(s), f_(f), still_low_rank_(low_rank) {
    if (*still_low_rank_) {
      low_rank_ = LowRankSchurAt(p, x, s, f);
      if (!low_rank_) *still_low_rank_ = false;
    }
    if (!low_rank_) dense_.emplace(Schur(p, x, s, f));
  }
  bool ok() const { return low_rank_ || dense_->ok(); }
  Eigen::VectorXd solve(const Eigen::VectorXd& h) const {
    if (low_rank_) {
      if (auto dz = low_rank_->Solve(h)) return *std::move(dz);
      low_rank_.reset();
      *still_low_rank_ = false;
      dense_.emplace(Schur(p_, x_, s_, f_));
    }
    if (!dense_->ok()) return Eigen::VectorXd::Constant(h.size(), std::numeric_limits<double>::quiet_NaN());
    return dense_->solve(h);
  }

 private:
  const Problem& p_;
  const Point& x_;
  const Point& s_;
  const Factors& f_;
  bool* still_low_rank_;
  mutable std::unique_ptr<LowRankSchur> low_rank_;
  mutable std::optional<SchurFactor> dense_;
};

struct Step {
  Eigen::VectorXd dz;
  Point dx, ds;
};

// μS⁻¹ − X − (X D + K) S⁻¹ for one matrix block (K null: none).
Eigen::MatrixXd Centred(const Eigen::MatrixXd& x, const Eigen::MatrixXd& d, const Eigen::MatrixXd* k,
                        const Eigen::MatrixXd& s_inverse, double mu) {
  return BySide(x.rows(), [&]<int N>() {
    const auto xv = View<N>(x);
    const auto si = View<N>(s_inverse);
    Square<N> t = xv * View<N>(d);
    if (k) t += View<N>(*k);
    return Eigen::MatrixXd(mu * si - xv - t * si);
  });
}

// The Newton step for target μ with the second-order term K (null: none).
bool Direction(const Problem& p, const Point& x, const Point& s, const Point& r,
               const Eigen::VectorXd& primal_residual, const Factors& f,
               const SchurSystem& schur, double mu, const Point* k, Step& st) {
  Point h = Zero(p);  // μS⁻¹ − X − (X R + K) S⁻¹
  for (size_t b = 0; b < p.matrices.size(); ++b) h.mat[b] = Centred(x.mat[b], r.mat[b], k ? &k->mat[b] : nullptr, f.s_inverse[b], mu);
  for (size_t b = 0; b < p.diagonals.size(); ++b) {
    Eigen::VectorXd t = x.diag[b].cwiseProduct(r.diag[b]);
    if (k) t += k->diag[b];
    h.diag[b] = (mu - t.array()).matrix().cwiseQuotient(s.diag[b]) - x.diag[b];
  }
  st.dz = schur.solve(Apply(p, h) - primal_residual);
  if (!st.dz.allFinite()) return false;
  st.ds = Slack(p, st.dz, /*with_constant=*/false);
  st.dx = Zero(p);
  for (size_t b = 0; b < p.matrices.size(); ++b) {
    st.ds.mat[b] += r.mat[b];
    const Eigen::MatrixXd dx = Centred(x.mat[b], st.ds.mat[b], k ? &k->mat[b] : nullptr, f.s_inverse[b], mu);
    st.dx.mat[b] = 0.5 * (dx + dx.transpose());
  }
  for (size_t b = 0; b < p.diagonals.size(); ++b) {
    st.ds.diag[b] += r.diag[b];
    Eigen::VectorXd t = x.diag[b].cwiseProduct(st.ds.diag[b]);
    if (k) t += k->diag[b];
    st.dx.diag[b] = (mu - t.array()).matrix().cwiseQuotient(s.diag[b]) - x.diag[b];
  }
  return true;
}

// The largest steps (primal: X, dual: z and S) to the boundary.
std::pair<double, double> StepsToBoundary(const Point& x, const Point& s, const Step& st,
                                          const Factors& f) {
  double ap = std::numeric_limits<double>::infinity(), ad = ap;
  for (size_t b = 0; b < x.mat.size(); ++b) {
    ap = std::min(ap, MaxStep(f.chol_x[b], st.dx.mat[b]));
    ad = std::min(ad, MaxStep(f.chol_s[b], st.ds.mat[b]));
  }
  for (size_t b = 0; b < x.diag.size(); ++b) {
    ap = std::min(ap, MaxStep(x.diag[b], st.dx.diag[b]));
    ad = std::min(ad, MaxStep(s.diag[b], st.ds.diag[b]));
  }
  return {ap, ad};
}

void Axpy(Point& v, double a, const Point& dv) {
  for (size_t b = 0; b < v.mat.size(); ++b) v.mat[b] += a * dv.mat[b];
  for (size_t b = 0; b < v.diag.size(); ++b) v.diag[b] += a * dv.diag[b];
}

// v + a·dv into v, with a halved until the new v is inside the cone (its
// factors, by `factor`, into f): 0.95 of the way to the boundary as the
// computed eigenvalues put it can, by their rounding, end outside a nearly
// singular block. When no halving helps, a itself, and f.ok false: the next
// iteration says so. The factors are those the next iteration works with.
template <typename Factor>
double StepInside(Point& v, const Point& dv, double a, Factor&& factor, Factors& f) {
  for (int halvings = 0; halvings < 30; ++halvings, a *= 0.5) {
    Point next = v;
    Axpy(next, a, dv);
    if (factor(next, f)) {
      v = std::move(next);
      return a;
    }
  }
  a *= std::pow(2.0, 30);
  Axpy(v, a, dv);
  f.ok = false;
  return a;
}

double Norm(const Point& v) { return std::sqrt(Inner(v, v)); }

std::string Text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", v);
  return text;
}

SolveResult Failed(const std::string& why, int iterations) {
  SolveResult r;
  r.status = SolveStatus::kFailed;
  r.iterations = iterations;
  r.solver_message = "small-block method: " + why;
  return r;
}

}  // namespace

SolveResult SolveSmallBlockForm(const SmallBlockProblem& p,
                                const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& to_y,
                                const Eigen::VectorXd& objective, double dual_offset,
                                const SmallBlockOptions& options) {
  if (p.dimension == 0) return Failed("no block", 0);

  // CSDP's starting point: X = 10a·I, S = 10b·I, z = 0.
  double a = 0.0, b = 0.0, f0_norm = 0.0;
  {
    std::vector<double> coefficient_norm(p.m, 0.0);
    for (const auto& blk : p.matrices) {
      f0_norm += blk.constant.squaredNorm();
      for (size_t t = 0; t < blk.variables.size(); ++t)
        coefficient_norm[blk.variables[t]] += blk.coefficients[t].squaredNorm();
    }
    for (const auto& d : p.diagonals) {
      f0_norm += d.constant.squaredNorm();
      for (int j = 0; j < p.m; ++j) coefficient_norm[j] += d.g.col(j).squaredNorm();
    }
    f0_norm = std::sqrt(f0_norm);
    double largest = f0_norm;
    for (int j = 0; j < p.m; ++j) {
      const double nj = std::sqrt(coefficient_norm[j]);
      a = std::max(a, (1.0 + std::abs(p.c(j))) / (1.0 + nj));
      largest = std::max(largest, nj);
    }
    a *= p.dimension;
    b = (1.0 + largest) / std::sqrt(static_cast<double>(p.dimension));
  }
  Point x = Zero(p), s = Zero(p);
  for (size_t k = 0; k < p.matrices.size(); ++k) {
    x.mat[k].diagonal().setConstant(10.0 * a);
    s.mat[k].diagonal().setConstant(10.0 * b);
  }
  for (size_t k = 0; k < p.diagonals.size(); ++k) {
    x.diag[k].setConstant(10.0 * a);
    s.diag[k].setConstant(10.0 * b);
  }
  Eigen::VectorXd z = Eigen::VectorXd::Zero(p.m);
  const double c_norm = p.c.norm();
  // The factors of the current X and S: made when a step is taken (the
  // check that it stays inside the cone), used by the next iteration.
  Factors factors;
  factors.ok = FactorX(x, factors) && FactorS(s, factors);
  bool low_rank = UseLowRank(p, options);  // cleared once refused (SchurSystem)

  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    // Residuals and the stopping test.
    const Eigen::VectorXd primal_residual = -p.c - Apply(p, x);
    Point r = Slack(p, z, /*with_constant=*/true);
    Axpy(r, -1.0, s);
    const double primal = p.c.dot(z);
    const double dual = ConstantInner(p, x);  // ⟨F0, X⟩
    const double pinf = primal_residual.norm() / (1.0 + c_norm);
    const double dinf = Norm(r) / (1.0 + f0_norm);
    const double gap = std::abs(dual - primal) / (1.0 + std::abs(primal) + std::abs(dual));
    if (!std::isfinite(primal) || !std::isfinite(dual))
      return Failed("a non-finite iterate", iteration);
    if (pinf <= options.tolerance && dinf <= options.tolerance && gap <= options.tolerance) {
      SolveResult out;
      out.status = SolveStatus::kOptimal;
      out.solver_code = 0;
      out.iterations = iteration;
      out.y = to_y(z);
      out.objective = objective.dot(out.y);
      out.dual_objective = dual_offset + dual;
      out.solver_message = "small-block method: optimal in " + std::to_string(iteration) +
                           " iterations (relative gap " + Text(gap) + ", infeasibilities " +
                           Text(pinf) + ", " + Text(dinf) + ")";
      return out;
    }
    if (iteration == options.max_iterations) break;

    if (!factors.ok) return Failed("an iterate left the cone (Cholesky failed)", iteration);
    const SchurSystem schur(p, x, s, factors, &low_rank);
    if (!schur.ok()) return Failed("the Schur complement is singular", iteration);
    const double mu = Inner(x, s) / p.dimension;

    // Predictor (μ → 0), then Mehrotra's corrector.
    Step affine;
    if (!Direction(p, x, s, r, primal_residual, factors, schur, 0.0, nullptr, affine))
      return Failed("a non-finite direction", iteration);
    auto [ap, ad] = StepsToBoundary(x, s, affine, factors);
    ap = std::min(1.0, ap);
    ad = std::min(1.0, ad);
    Point xa = x, sa = s;
    Axpy(xa, ap, affine.dx);
    Axpy(sa, ad, affine.ds);
    const double mu_affine = std::max(0.0, Inner(xa, sa)) / p.dimension;
    const double sigma = std::clamp(std::pow(mu_affine / mu, 3.0), 0.0, 1.0);
    Point second = Zero(p);
    for (size_t k = 0; k < p.matrices.size(); ++k)
      second.mat[k] = BySide(affine.dx.mat[k].rows(), [&]<int N>() {
        return Eigen::MatrixXd(View<N>(affine.dx.mat[k]) * View<N>(affine.ds.mat[k]));
      });
    for (size_t k = 0; k < p.diagonals.size(); ++k)
      second.diag[k] = affine.dx.diag[k].cwiseProduct(affine.ds.diag[k]);
    Step step;
    if (!Direction(p, x, s, r, primal_residual, factors, schur, sigma * mu, &second, step))
      return Failed("a non-finite direction", iteration);
    std::tie(ap, ad) = StepsToBoundary(x, s, step, factors);
    ap = std::min(1.0, 0.95 * ap);
    ad = std::min(1.0, 0.95 * ad);
    if (ap < 1e-12 && ad < 1e-12) return Failed("the steps vanished", iteration);
    Factors next;
    ap = StepInside(x, step.dx, ap, FactorX, next);
    ad = StepInside(s, step.ds, ad, FactorS, next);
    z += ad * step.dz;
    factors = std::move(next);
  }
  return Failed("no convergence in " + std::to_string(options.max_iterations) + " iterations",
                options.max_iterations);
}

SolveResult SolveThroughBlockForm(const ConvexProgram& program, const BlockForm& form,
                                  const SmallBlockOptions& options) {
  if (auto decided = DecidedWithoutSolver(form, program, "the small-block method")) return *decided;
  if (form.free_direction) return Failed("a variable in no block has a nonzero objective", 0);
  const SmallBlockProblem p = SmallBlockFormOf(form);
  return SolveSmallBlockForm(p, [&form](const Eigen::VectorXd& z) { return form.ToY(z); },
                             program.objective(), form.objective_offset, options);
}

SolveResult OnOneBlasThread(const std::function<SolveResult()>& solve) {
  const auto start = std::chrono::steady_clock::now();
  SolveResult r;
  {
    const NativeNumericsLock lock;
    const SingleThreadedBlas one_thread(lock);
    r = solve();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

SolveResult SolveSmallBlocks(const ConvexProgram& program, const SmallBlockOptions& options) {
  return OnOneBlasThread([&] { return SolveThroughBlockForm(program, ReduceToBlocks(program), options); });
}


}  // namespace gig::sdp
