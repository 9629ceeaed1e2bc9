// The Lemke–Howson algorithm on a bimatrix game (Lemke & Howson, "Equilibrium
// points of bimatrix games", SIAM J. Appl. Math. 12, 1964), in the tableau
// form of von Stengel ("Computing equilibria for two-person games", Handbook
// of Game Theory 3, 2002, §3.4) on the best-response polytopes of
// gig/finite/best_response_polytope.h.
//
// From the artificial equilibrium (0, 0) the missing label k is entered and
// pivoting alternates between the two tableaux, always entering the
// duplicate label, until label k leaves: the end is an equilibrium. Ties in
// the ratio test (degenerate games) are broken by the lexicographic rule:
// rows are compared on (rhs, row of the current basis inverse) / pivot
// entry, which is the same as perturbing the right-hand sides by (ε, ε², ...)
// and keeps the path from cycling, so every run terminates.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/finite/equilibrium_enumeration.h"

namespace gig::finite {

struct LemkeHowsonResult {
  int dropped_label = 0;  // 0..m−1 a row action, m..m+n−1 a column action
  BimatrixEquilibrium equilibrium;
  int pivots = 0;  // pivots in both tableaux together
};

struct LemkeHowsonOptions {
  // A pivot column entry counts as positive above this; ratios closer than
  // this (relative) are a tie, broken by the next lexicographic component.
  double tolerance = 1e-10;
  int max_pivots = 100000;  // exceeded: gig::Error (paths can be exponential)
};

// The equilibrium reached by dropping `label`. Throws gig::Error on invalid
// payoffs, a label out of range, the pivot limit, or when rounding made the
// end point fail the equilibrium check (every action played is a best
// response to within 1e-7 of the payoff range).
LemkeHowsonResult LemkeHowson(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int label,
                              const LemkeHowsonOptions& options = {});

// LemkeHowson from each of the m + n labels, in label order.
std::vector<LemkeHowsonResult> LemkeHowsonAllLabels(const Eigen::MatrixXd& a,
                                                    const Eigen::MatrixXd& b,
                                                    const LemkeHowsonOptions& options = {});

}  // namespace gig::finite
