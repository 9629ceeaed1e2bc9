// An independent truth for a leader committing over two followers (unit and
// integration tests): the followers' pure equilibria of the game induced by
// a commitment x, the optimistic or pessimistic one for the leader, and the
// leader's best commitment, all by direct loops over the payoff tables (not
// gig/finite/pure_equilibria.h nor the LPs under test).
//
// The rule stated in docs/model.md: (j, k) is an equilibrium when neither
// follower gains more than 1e-9 × its payoff range by deviating alone;
// among equilibria the best (worst) leader's value, values within 1e-9 × the
// leader's payoff range equal, the first (j, then k) of those; among pure
// commitments the first action with the best value; an x with no pure
// equilibrium is infeasible.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "gig/finite/normal_form.h"
#include "gig/finite/polytope_vertices.h"

namespace gig::finite::testing {

// A three-player game's tables: t[p][i][j][k], leader 0, followers 1 and 2.
struct ThreeTables {
  int m = 0, n1 = 0, n2 = 0;
  std::vector<std::vector<std::vector<std::vector<double>>>> t;  // [p][i][j][k]
  double range[3] = {1, 1, 1};

  explicit ThreeTables(const NormalFormGame& g)
      : m(g.num_actions(0)), n1(g.num_actions(1)), n2(g.num_actions(2)) {
    t.assign(3, std::vector(m, std::vector(n1, std::vector(n2, 0.0))));
    for (int p = 0; p < 3; ++p) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n1; ++j)
          for (int k = 0; k < n2; ++k) {
            t[p][i][j][k] = g.payoff(p, {i, j, k});
            lo = std::min(lo, t[p][i][j][k]);
            hi = std::max(hi, t[p][i][j][k]);
          }
      range[p] = hi > lo ? hi - lo : std::max(1.0, std::max(std::abs(lo), std::abs(hi)));
    }
  }
  // Player p's expected payoff at (x, j, k).
  double U(int p, const Eigen::VectorXd& x, int j, int k) const {
    double u = 0;
    for (int i = 0; i < m; ++i) u += x[i] * t[p][i][j][k];
    return u;
  }
  bool IsEquilibrium(const Eigen::VectorXd& x, int j, int k) const {
    for (int a = 0; a < n1; ++a)
      if (U(1, x, a, k) > U(1, x, j, k) + 1e-9 * range[1]) return false;
    for (int b = 0; b < n2; ++b)
      if (U(2, x, j, b) > U(2, x, j, k) + 1e-9 * range[2]) return false;
    return true;
  }
};

struct Pick {
  int j = -1, k = -1;
  double value = 0;   // the leader's
  int equilibria = 0;
};

// The followers' selected pure equilibrium at x (nullopt: none).
inline std::optional<Pick> Select(const ThreeTables& g, const Eigen::VectorXd& x, bool optimistic) {
  std::vector<Pick> eq;
  for (int j = 0; j < g.n1; ++j)
    for (int k = 0; k < g.n2; ++k)
      if (g.IsEquilibrium(x, j, k)) eq.push_back({j, k, g.U(0, x, j, k), 0});
  if (eq.empty()) return std::nullopt;
  double best = eq[0].value;
  for (const Pick& e : eq) best = optimistic ? std::max(best, e.value) : std::min(best, e.value);
  for (Pick e : eq)
    if (std::abs(e.value - best) <= 1e-9 * g.range[0]) {
      e.equilibria = static_cast<int>(eq.size());
      return e;
    }
  return std::nullopt;  // unreachable
}

struct PureTruth {
  int action = -1;  // −1: no action leaves the followers a pure equilibrium
  Pick pick;
  std::vector<std::optional<Pick>> per_action;
};

inline PureTruth BestPureCommitment(const ThreeTables& g, bool optimistic) {
  PureTruth truth;
  for (int i = 0; i < g.m; ++i) {
    truth.per_action.push_back(Select(g, Eigen::VectorXd::Unit(g.m, i), optimistic));
    const auto& p = truth.per_action.back();
    if (p && (truth.action < 0 || p->value > truth.pick.value + 1e-9 * g.range[0])) {
      truth.action = i;
      truth.pick = *p;
    }
  }
  return truth;
}

// The optimistic value at x; −∞ when there is no pure equilibrium.
inline double OptimisticValue(const ThreeTables& g, const Eigen::VectorXd& x) {
  const auto p = Select(g, x, true);
  return p ? p->value : -std::numeric_limits<double>::infinity();
}

// m = 2, x = (t, 1 − t): every region where (j, k) is an equilibrium is an
// interval whose ends are 0, 1 or a root of a follower's payoff difference,
// and the leader's payoff is linear on it: its best is at one of those
// points. Returns the best optimistic value over them, and where.
inline std::pair<double, double> BestMixedByBreakpoints(const ThreeTables& g) {
  std::vector<double> ts{0.0, 1.0};
  const auto root = [&](double d0, double d1) {  // d(t) = t d0 + (1 − t) d1
    if (d0 != d1) {
      const double t = d1 / (d1 - d0);
      if (t >= 0 && t <= 1) ts.push_back(t);
    }
  };
  for (int j = 0; j < g.n1; ++j)
    for (int k = 0; k < g.n2; ++k) {
      for (int a = 0; a < g.n1; ++a)
        root(g.t[1][0][a][k] - g.t[1][0][j][k], g.t[1][1][a][k] - g.t[1][1][j][k]);
      for (int b = 0; b < g.n2; ++b)
        root(g.t[2][0][j][b] - g.t[2][0][j][k], g.t[2][1][j][b] - g.t[2][1][j][k]);
    }
  std::pair<double, double> best{-std::numeric_limits<double>::infinity(), -1};
  for (double t : ts) {
    Eigen::VectorXd x(2);
    x << t, 1 - t;
    const double v = OptimisticValue(g, x);
    if (v > best.first) best = {v, t};
  }
  return best;
}

// Any m: for each (j, k), the best vertex of {x ∈ simplex : (j, k) is an
// equilibrium at x} (EnumerateVertices, a second method beside the LPs).
inline double BestMixedByVertices(const ThreeTables& g) {
  double best = -std::numeric_limits<double>::infinity();
  const int m = g.m;
  for (int j = 0; j < g.n1; ++j)
    for (int k = 0; k < g.n2; ++k) {
      std::vector<Eigen::RowVectorXd> rows;
      for (int a = 0; a < g.n1; ++a) {
        Eigen::RowVectorXd r(m);
        for (int i = 0; i < m; ++i) r[i] = g.t[1][i][a][k] - g.t[1][i][j][k];
        if (a != j) rows.push_back(r);
      }
      for (int b = 0; b < g.n2; ++b) {
        Eigen::RowVectorXd r(m);
        for (int i = 0; i < m; ++i) r[i] = g.t[2][i][j][b] - g.t[2][i][j][k];
        if (b != k) rows.push_back(r);
      }
      Eigen::MatrixXd gm(static_cast<Eigen::Index>(rows.size()) + m + 2, m);
      Eigen::VectorXd h = Eigen::VectorXd::Zero(gm.rows());
      Eigen::Index r = 0;
      for (const auto& row : rows) gm.row(r++) = row;
      gm.middleRows(r, m) = -Eigen::MatrixXd::Identity(m, m);
      r += m;
      gm.row(r) = Eigen::RowVectorXd::Ones(m);
      h[r++] = 1;
      gm.row(r) = -Eigen::RowVectorXd::Ones(m);
      h[r++] = -1;
      for (const PolytopeVertex& v : EnumerateVertices(gm, h)) best = std::max(best, g.U(0, v.point, j, k));
    }
  return best;
}

// The best optimistic value over the grid {x = c / n : c ∈ ℕᵐ, Σc = n}.
inline double BestOnGrid(const ThreeTables& g, int n) {
  double best = -std::numeric_limits<double>::infinity();
  std::vector<int> c(g.m, 0);
  const std::function<void(int, int)> visit = [&](int i, int left) {
    if (i == g.m - 1) {
      c[i] = left;
      Eigen::VectorXd x(g.m);
      for (int q = 0; q < g.m; ++q) x[q] = static_cast<double>(c[q]) / n;
      best = std::max(best, OptimisticValue(g, x));
      return;
    }
    for (int v = 0; v <= left; ++v) {
      c[i] = v;
      visit(i + 1, left - v);
    }
  };
  visit(0, n);
  return best;
}

}  // namespace gig::finite::testing
