#include "gig/finite/pivoting_vertices.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gig/error.h"
#include "gig/stopping.h"

namespace gig::finite {
namespace {

// Ties of the ratio test are decided at this relative precision: the
// quantities compared are of order 1 (entries of M are positive and of unit
// size after the payoffs' normalisation).
constexpr double kTie = 1e-9;
// A column entry at most this fraction of the column's largest is no pivot.
constexpr double kPivot = 1e-11;


bool Less(double a, double b) {
  return a < b && b - a > kTie * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

void SetBit(std::vector<std::uint64_t>& bits, int i) { bits[i / 64] |= std::uint64_t{1} << (i % 64); }
void ClearBit(std::vector<std::uint64_t>& bits, int i) {
  bits[i / 64] &= ~(std::uint64_t{1} << (i % 64));
}

void Validate(const Eigen::MatrixXd& m, const std::vector<int>& label_of, int label_count) {
  if (m.rows() < 1 || m.cols() < 1) throw Error("vertex pivoting: the matrix is empty");
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!(m(i, j) > 0.0) || !std::isfinite(m(i, j)))
        throw Error("vertex pivoting: entry (" + std::to_string(i) + ", " + std::to_string(j) +
                    ") is not a positive finite number");
  if (label_of.size() != static_cast<std::size_t>(m.rows() + m.cols()))
    throw Error("vertex pivoting: expected one label per variable and row");
  std::vector<char> used(std::max(label_count, 0), 0);
  for (int l : label_of) {
    if (l < 0 || l >= label_count || used[l])
      throw Error("vertex pivoting: labels must be distinct and in [0, label_count)");
    used[l] = 1;
  }
}

// The tableau T = B⁻¹[M I 1] of a basis B (k rows, d + k + 1 columns, column
// major: the ratio test reads columns): column v < d + k is variable v's, the
// last the basic values; the columns d..d+k−1 are B⁻¹, the lexicographic
// rule's perturbation terms.
class VertexTableau {
 public:
  explicit VertexTableau(const Eigen::MatrixXd& m)
      : m_(m), k_(static_cast<int>(m.rows())), d_(static_cast<int>(m.cols())),
        cols_(d_ + k_ + 1), t_(static_cast<std::size_t>(k_) * cols_), basic_(k_), column_(k_) {}

  int k() const { return k_; }
  int d() const { return d_; }
  // Row i's basic variable; column c.
  int basic(int i) const { return basic_[i]; }
  const double* column(int c) const { return &t_[static_cast<std::size_t>(c) * k_]; }
  double at(int i, int c) const { return column(c)[i]; }
  double value(int i) const { return at(i, d_ + k_); }

  // The tableau of the basis whose variables are the set bits of `basis`,
  // reached from this one by a pivot for each variable to enter (on the row,
  // among those whose variable is to leave, where its entry is largest), or
  // solved afresh from [M I 1] (the all-slack basis) when that meets a small
  // pivot or after kRefresh pivots, so that rounding cannot build up. False
  // when the basis is singular.
  bool MoveTo(const std::uint64_t* basis) {
    if (!fresh_ || pivots_ >= kRefresh || !Enter(basis, kStablePivot)) {
      Reset();
      if (!Enter(basis, kSingular)) return false;
      pivots_ = 0;
      fresh_ = true;
    }
    return true;
  }

 private:
  // A basis matrix is singular when its best pivot is below this (entries of
  // M are in [½, 1]); a pivot from a previous basis is accepted above
  // kStablePivot of its column's largest entry.
  static constexpr double kSingular = 1e-12;
  static constexpr double kStablePivot = 1e-3;
  static constexpr int kRefresh = 64;

  void Reset() {
    std::fill(t_.begin(), t_.end(), 0.0);
    for (int v = 0; v < d_; ++v)
      for (int i = 0; i < k_; ++i) t_[static_cast<std::size_t>(v) * k_ + i] = m_(i, v);
    for (int i = 0; i < k_; ++i) {
      t_[static_cast<std::size_t>(d_ + i) * k_ + i] = 1.0;
      t_[static_cast<std::size_t>(d_ + k_) * k_ + i] = 1.0;
      basic_[i] = d_ + i;
    }
  }

  bool Enter(const std::uint64_t* basis, double relative) {
    const auto in_basis = [&](int v) { return (basis[v / 64] >> (v % 64)) & 1; };
    std::vector<char>& basic_now = scratch_;
    basic_now.assign(d_ + k_, 0);
    for (int i = 0; i < k_; ++i) basic_now[basic_[i]] = 1;
    for (int v = 0; v < d_ + k_; ++v) {
      if (!in_basis(v) || basic_now[v]) continue;
      const double* col = column(v);
      int best = -1;
      double size = 0.0, largest = 0.0;
      for (int i = 0; i < k_; ++i) {
        largest = std::max(largest, std::abs(col[i]));
        if (!in_basis(basic_[i]) && std::abs(col[i]) > size) {
          size = std::abs(col[i]);
          best = i;
        }
      }
      if (best < 0 || !(size > relative * std::max(largest, 1.0))) return false;
      basic_now[basic_[best]] = 0;
      basic_now[v] = 1;
      Pivot(best, v);
    }
    return true;
  }

  // Variable e enters on row r.
  void Pivot(int r, int e) {
    std::copy(column(e), column(e) + k_, column_.begin());
    const double* __restrict pivot_column = column_.data();
    const double p = pivot_column[r];
    const int k = k_;
    for (int c = 0; c < cols_; ++c) {
      double* __restrict tc = &t_[static_cast<std::size_t>(c) * k_];
      if (tc[r] == 0.0) continue;  // the other basic variables' unit columns
      const double x = tc[r] / p;
      if (x == 0.0) continue;
      for (int i = 0; i < k; ++i) tc[i] -= pivot_column[i] * x;
      tc[r] = x;
    }
    double* te = &t_[static_cast<std::size_t>(e) * k_];
    std::fill(te, te + k_, 0.0);
    te[r] = 1.0;
    basic_[r] = e;
    ++pivots_;
  }

  const Eigen::MatrixXd& m_;
  int k_, d_, cols_;
  std::vector<double> t_;
  std::vector<int> basic_;
  std::vector<double> column_;
  std::vector<char> scratch_;
  int pivots_ = 0;
  bool fresh_ = false;  // the tableau holds some basis
};

// Row i before row l in the lexicographic order of (B⁻¹1, B⁻¹) / column.
bool LexBefore(const VertexTableau& t, int e, int i, int l) {
  const double ci = t.at(i, e), cl = t.at(l, e);
  const int d = t.d(), k = t.k();
  // The values first, then B⁻¹'s columns.
  double ri = t.value(i) / ci, rl = t.value(l) / cl;
  if (Less(ri, rl)) return true;
  if (Less(rl, ri)) return false;
  for (int c = d; c < d + k; ++c) {
    // Two zeros are two zero ratios, tied: B⁻¹ is mostly zeros (a basic
    // slack's column of it is a unit vector), so most steps end here.
    if (t.at(i, c) == 0.0 && t.at(l, c) == 0.0) continue;
    ri = t.at(i, c) / ci;
    rl = t.at(l, c) / cl;
    if (Less(ri, rl)) return true;
    if (Less(rl, ri)) return false;
  }
  return false;
}

}  // namespace

PivotedVertices EnumerateVerticesByPivoting(const Eigen::MatrixXd& m,
                                            const std::vector<int>& label_of, int label_count,
                                            double tolerance) {
  Validate(m, label_of, label_count);
  const int k = static_cast<int>(m.rows()), d = static_cast<int>(m.cols()), vars = d + k;
  const int basis_words = (vars + 63) / 64, label_words = (label_count + 63) / 64;
  const Eigen::VectorXd row_size = m.cwiseAbs().rowwise().sum();

  PivotedVertices result;
  result.labels = BitsetTable(label_words);
  BitsetTable bases(basis_words);
  std::vector<std::uint64_t> key(basis_words, 0), next(basis_words),
      labels(label_words);
  for (int r = 0; r < k; ++r) SetBit(key, d + r);  // all slacks basic: z = 0
  std::vector<std::size_t> pending{bases.Insert(key.data()).first};
  // Per basis, the entering variables whose neighbour is already known: the
  // perturbed polytope is simple, so the pivot from B (e enters, l leaves) to
  // N has the pivot from N with l entering, back to B, as its reverse (l's
  // entry in N's tableau is 1/p > 0, and the lexicographic ratio test's row
  // is unique). Each edge is then ratio-tested from one end only.
  std::vector<std::uint64_t> known(basis_words, 0), skip(basis_words);
  // Per basis, whether it was found by a pivot whose leaving variable was
  // exactly 0: a step of length 0, so its vertex is the one it was found
  // from (the same values; the entering variable basic at 0 and the leaving
  // one nonbasic carry the same labels), whose labels are in already.
  std::vector<char> repeats(1, 0);

  VertexTableau t(m);
  std::vector<char> is_basic(vars);
  std::vector<double> z(d);
  std::vector<int> candidate(k);
  while (!pending.empty()) {
    if ((result.bases & 1023) == 0) ThrowIfStopRequested();
    ++result.bases;
    const std::size_t current = pending.back();
    std::copy(bases[current], bases[current] + basis_words, key.begin());
    pending.pop_back();
    std::copy(&known[current * basis_words], &known[current * basis_words] + basis_words,
              skip.begin());

    if (!t.MoveTo(key.data()))
      throw Error("vertex pivoting: a basis reached by pivoting is singular");

    std::fill(is_basic.begin(), is_basic.end(), 0);
    for (int i = 0; i < k; ++i) is_basic[t.basic(i)] = 1;
    if (!repeats[current]) {
      // The vertex: its labels are the nonbasic variables and the basic ones at 0.
      std::fill(z.begin(), z.end(), 0.0);
      for (int i = 0; i < k; ++i)
        if (t.basic(i) < d) z[t.basic(i)] = t.value(i);
      double z_size = 0.0;
      for (double v : z) z_size = std::max(z_size, std::abs(v));
      std::fill(labels.begin(), labels.end(), 0);
      for (int v = 0; v < vars; ++v)
        if (!is_basic[v]) SetBit(labels, label_of[v]);
      for (int i = 0; i < k; ++i) {
        const int v = t.basic(i);
        const double scale = v < d ? z_size : 1.0 + row_size[v - d] * z_size;
        if (std::abs(t.value(i)) <= tolerance * scale) SetBit(labels, label_of[v]);
      }
      result.labels.Insert(labels.data());
    }

    // Its neighbours: one per entering variable, the leaving one by the
    // lexicographic ratio test.
    for (int e = 0; e < vars; ++e) {
      if (is_basic[e] || ((skip[e / 64] >> (e % 64)) & 1)) continue;
      const double* col = t.column(e);
      double size = 0.0;
      for (int i = 0; i < k; ++i) size = std::max(size, std::abs(col[i]));
      const double threshold = kPivot * size;
      // The least ratio value/column (compared without dividing: the
      // candidates' column entries are positive), then the lexicographic
      // rule among the rows tied with it.
      int leave = -1, rows = 0;
      for (int i = 0; i < k; ++i)
        if (col[i] > threshold) {
          candidate[rows++] = i;
          if (leave < 0 || t.value(i) * col[leave] < t.value(leave) * col[i]) leave = i;
        }
      if (leave < 0) continue;  // an unbounded edge: none when M > 0
      const double least = t.value(leave) / col[leave];
      const double tied = least + kTie * std::max(1.0, std::abs(least));
      const int first = leave;
      for (int c = 0; c < rows; ++c) {
        const int i = candidate[c];
        if (i != first && t.value(i) <= tied * col[i] && LexBefore(t, e, i, leave)) leave = i;
      }
      next = key;
      ClearBit(next, t.basic(leave));
      SetBit(next, e);
      const auto [index, added] = bases.Insert(next.data());
      if (added) {
        pending.push_back(index);
        known.resize(known.size() + basis_words, 0);
        repeats.push_back(t.value(leave) == 0.0);
      }
      const int back = t.basic(leave);  // entering there leads back here
      known[index * basis_words + back / 64] |= std::uint64_t{1} << (back % 64);
    }
  }
  return result;
}

}  // namespace gig::finite
