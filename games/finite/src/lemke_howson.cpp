#include "gig/finite/lemke_howson.h"

#include <cmath>
#include <string>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/normal_form.h"
#include "gig/stopping.h"

namespace gig::finite {
namespace {

// One tableau: rows are the equations with one basic variable each,
// columns the m + n variables (variable id = its label) and the rhs last.
// The initial basis is the slack variables, whose columns therefore hold the
// current basis inverse: the lexicographic ratio test reads them.
struct LemkeTableau {
  Eigen::MatrixXd t;
  std::vector<int> basis;       // basis[row] = variable id
  std::vector<int> slack_ids;   // the initial basis, in row order

  bool IsBasic(int id) const {
    for (int b : basis)
      if (b == id) return true;
    return false;
  }

  // The row that leaves when `entering` enters, by the lexicographic
  // minimum ratio test; -1 if the column has no positive entry (cannot
  // happen on bounded polytopes).
  int LeavingRow(int entering, double tol) const {
    const int rhs = static_cast<int>(t.cols()) - 1;
    int best = -1;
    for (int r = 0; r < t.rows(); ++r) {
      if (t(r, entering) <= tol) continue;
      if (best < 0 || LexLess(r, best, entering, rhs, tol)) best = r;
    }
    return best;
  }

  // Row r's (rhs, basis-inverse row)/pivot is lexicographically below row s's.
  bool LexLess(int r, int s, int e, int rhs, double tol) const {
    auto compare = [&](int col) {
      const double u = t(r, col) / t(r, e), v = t(s, col) / t(s, e);
      const double scale = std::max({1.0, std::abs(u), std::abs(v)});
      if (u < v - tol * scale) return -1;
      if (u > v + tol * scale) return 1;
      return 0;
    };
    if (int c = compare(rhs)) return c < 0;
    for (int id : slack_ids)
      if (int c = compare(id)) return c < 0;
    return false;  // identical rows: impossible for an invertible basis
  }

  // Gauss–Jordan pivot on (row, col); returns the variable that left.
  int Pivot(int row, int col) {
    t.row(row) /= t(row, col);
    for (int r = 0; r < t.rows(); ++r)
      if (r != row && t(r, col) != 0.0) t.row(r) -= t(r, col) * t.row(row);
    const int left = basis[row];
    basis[row] = col;
    return left;
  }

  // The values of variables first..first+count−1 at the current basis.
  Eigen::VectorXd Values(int first, int count) const {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(count);
    for (int r = 0; r < t.rows(); ++r)
      if (basis[r] >= first && basis[r] < first + count) v[basis[r] - first] = t(r, t.cols() - 1);
    return v;
  }
};

// P's tableau  B⁺ᵀx + r = 1 (n rows) and Q's  s + A⁺y = 1 (m rows).
void InitialTableaux(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, LemkeTableau& p, LemkeTableau& q) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  p.t = Eigen::MatrixXd::Zero(n, m + n + 1);
  p.t.leftCols(m) = PositiveUnitPayoffs(b).transpose();
  p.t.block(0, m, n, n).setIdentity();
  p.t.col(m + n).setOnes();
  for (int j = 0; j < n; ++j) p.slack_ids.push_back(m + j);
  p.basis = p.slack_ids;
  q.t = Eigen::MatrixXd::Zero(m, m + n + 1);
  q.t.leftCols(m).setIdentity();
  q.t.block(0, m, m, n) = PositiveUnitPayoffs(a);
  q.t.col(m + n).setOnes();
  for (int i = 0; i < m; ++i) q.slack_ids.push_back(i);
  q.basis = q.slack_ids;
}

// Every action with positive probability is a best response, to within
// tol·(payoff scale): the check that rounding did not lead astray.
bool IsEquilibrium(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::VectorXd& x,
                   const Eigen::VectorXd& y, double tol) {
  const Eigen::VectorXd row_values = a * y;
  const Eigen::RowVectorXd column_values = x.transpose() * b;
  const double ta = tol * PayoffScale(a);
  const double tb = tol * PayoffScale(b);
  return x.dot(row_values) >= row_values.maxCoeff() - ta &&
         column_values.dot(y) >= column_values.maxCoeff() - tb;
}

}  // namespace

LemkeHowsonResult LemkeHowson(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int label,
                              const LemkeHowsonOptions& options) {
  ValidateBimatrix(a, b, "Lemke–Howson");
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  if (label < 0 || label >= m + n)
    throw Error("Lemke–Howson: label " + std::to_string(label) + " is not in 0.." +
                std::to_string(m + n - 1));
  LemkeTableau p, q;
  InitialTableaux(a, b, p, q);
  LemkeHowsonResult result;
  result.dropped_label = label;
  // Label k < m is x_k's (nonbasic in P at x = 0), k ≥ m is y's (nonbasic in Q).
  LemkeTableau* current = label < m ? &p : &q;
  LemkeTableau* other = label < m ? &q : &p;
  int entering = label;
  for (;;) {
    ThrowIfStopRequested();  // a path can be exponentially long
    if (result.pivots >= options.max_pivots)
      throw Error("Lemke–Howson: no equilibrium after " + std::to_string(options.max_pivots) +
                  " pivots from label " + std::to_string(label));
    const int row = current->LeavingRow(entering, options.tolerance);
    if (row < 0)
      throw Error("Lemke–Howson: unbounded ray from label " + std::to_string(label) +
                  " (rounding broke the tableau)");
    const int left = current->Pivot(row, entering);
    ++result.pivots;
    if (left == label) break;  // the missing label is back: completely labelled
    // The label that left is now nonbasic in both tableaux: enter it in the other.
    entering = left;
    std::swap(current, other);
    if (current->IsBasic(entering))
      throw Error("Lemke–Howson: lost complementarity (rounding broke the tableau)");
  }
  const Eigen::VectorXd x = p.Values(0, m), y = q.Values(m, n);
  BimatrixEquilibrium& e = result.equilibrium;
  e.row = ToProbabilities(x);
  e.column = ToProbabilities(y);
  if (!IsEquilibrium(a, b, e.row, e.column, 1e-7))
    throw Error("Lemke–Howson: the end point from label " + std::to_string(label) +
                " is not an equilibrium (rounding)");
  e.row_payoff = e.row.dot(a * e.column);
  e.column_payoff = e.row.dot(b * e.column);
  return result;
}

std::vector<LemkeHowsonResult> LemkeHowsonAllLabels(const Eigen::MatrixXd& a,
                                                    const Eigen::MatrixXd& b,
                                                    const LemkeHowsonOptions& options) {
  std::vector<LemkeHowsonResult> results;
  for (int k = 0; k < a.rows() + a.cols(); ++k) results.push_back(LemkeHowson(a, b, k, options));
  return results;
}

}  // namespace gig::finite
