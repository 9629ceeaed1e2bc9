// The best-response polytopes of a bimatrix game (A, B), m × n, with the
// payoffs first made positive and of unit size,
//     A⁺ = ((A − min A) / (max A − min A) + 1) / 2   (B⁺ likewise; all 1 when
// A is constant), which changes neither best responses nor equilibria (a
// positive affine map of each player's payoffs) and does not depend on the
// payoffs' scale: A and 10ᵏA give the same A⁺ up to rounding. Then
//     P = {x ∈ ℝᵐ : x ≥ 0, B⁺ᵀx ≤ 1},   Q = {y ∈ ℝⁿ : A⁺y ≤ 1, y ≥ 0}.
// Labels 0..m−1 are the row player's actions, m..m+n−1 the column player's.
// Constraint r of either polytope carries label r: in P, row i < m is
// x_i ≥ 0 and row m+j is (B⁺ᵀx)_j ≤ 1; in Q, row i is (A⁺y)_i ≤ 1 and row
// m+j is y_j ≥ 0. A pair (x, y) ≠ (0, 0) of points whose tight constraints
// together carry every label is a Nash equilibrium after scaling x and y to
// probability vectors (von Stengel, "Computing equilibria for two-person
// games", Handbook of Game Theory 3, 2002, §3).
#pragma once

#include <Eigen/Dense>

namespace gig::finite {

// ((M − min M) / (max M − min M) + 1) / 2: entries in [½, 1], the largest 1
// (all 1 when M is constant).
Eigen::MatrixXd PositiveUnitPayoffs(const Eigen::MatrixXd& m);

// The size of M's payoffs that tolerances are relative to: max M − min M,
// else (M constant) max |M|, else 1 (M = 0).
double PayoffScale(const Eigen::MatrixXd& m);

struct BestResponsePolytopes {
  Eigen::MatrixXd p_matrix;  // P = {x : p_matrix x ≤ p_rhs}, (m+n) × m
  Eigen::VectorXd p_rhs;
  Eigen::MatrixXd q_matrix;  // Q = {y : q_matrix y ≤ q_rhs}, (m+n) × n
  Eigen::VectorXd q_rhs;
};

// Validates (A, B) (gig/finite/normal_form.h) and builds P and Q.
BestResponsePolytopes MakeBestResponsePolytopes(const Eigen::MatrixXd& a,
                                                const Eigen::MatrixXd& b);

// v / Σv: a nonzero point of P or Q as a mixed strategy.
Eigen::VectorXd ToProbabilities(const Eigen::VectorXd& v);

}  // namespace gig::finite
