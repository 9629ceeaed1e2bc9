// An independent truth for the Stackelberg commitment tests (unit and
// integration): the leader's best commitment value by brute force over the
// vertices of each follower reply's region, not by the LPs under test.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

#include "gig/finite/polytope_vertices.h"

namespace gig::finite::testing {

// The leader's best value under commitment by brute force: for each reply j
// the vertices of {x : x ≥ 0, Σx = 1, (B e_k − B e_j)ᵀx ≤ 0 ∀k ≠ j}.
inline double BruteForceCommitmentValue(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  double best = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    Eigen::MatrixXd g(n - 1 + m + 2, m);
    Eigen::VectorXd h = Eigen::VectorXd::Zero(g.rows());
    int r = 0;
    for (int k = 0; k < n; ++k)
      if (k != j) g.row(r++) = (b.col(k) - b.col(j)).transpose();
    g.middleRows(r, m) = -Eigen::MatrixXd::Identity(m, m);
    r += m;
    g.row(r) = Eigen::RowVectorXd::Ones(m);  // Σx ≤ 1 and −Σx ≤ −1: Σx = 1
    h[r++] = 1;
    g.row(r) = -Eigen::RowVectorXd::Ones(m);
    h[r++] = -1;
    for (const PolytopeVertex& v : EnumerateVertices(g, h)) best = std::max(best, v.point.dot(a.col(j)));
  }
  return best;
}

}  // namespace gig::finite::testing
