// All extreme Nash equilibria of a bimatrix game, degenerate games included.
//
// The vertices of the best-response polytopes P and Q
// (gig/finite/best_response_polytope.h) are enumerated, each with its full
// set of tight constraints (its labels); every pair of nonzero vertices
// (x, y) whose labels together cover all m + n is an extreme equilibrium, and
// every extreme equilibrium is such a pair (Avis, Rosenberg, Savani & von
// Stengel, "Enumeration of Nash equilibria for two-player games", Economic
// Theory 42, 2010). In a nondegenerate game a vertex has exactly d labels and
// pairs with at most one vertex; in a degenerate one a vertex has more than d
// labels and pairs with every vertex of a face of the other polytope, each
// pair listed. This is the set lrsnash prints.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/finite/polytope_vertices.h"

namespace gig::finite {

struct BimatrixEquilibrium {
  Eigen::VectorXd row;     // x, the row player's mixed strategy
  Eigen::VectorXd column;  // y, the column player's
  double row_payoff = 0;     // xᵀAy
  double column_payoff = 0;  // xᵀBy
};

// Every extreme equilibrium once. The vertices are found by lexicographic
// pivoting (gig/finite/pivoting_vertices.h) and matched by their labels; the
// vertices of the equilibria are then solved as the brute force solves them
// (SolveVertex: the same points, and their labels checked against the
// pivoting's). Ordered by the row vertex then the column vertex, each in the
// order the brute force finds them (the lexicographic order of their first
// independent subset of tight constraints), so the list is the one
// EnumerateExtremeEquilibriaBySubsets returns. Throws gig::Error on invalid
// payoffs, or when the two solves of a vertex disagree on its labels (a game
// degenerate within rounding) and the brute force is beyond
// options.max_subsets.
std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibria(const Eigen::MatrixXd& a,
                                                            const Eigen::MatrixXd& b,
                                                            const VertexOptions& options = {});

// The same by brute force (EnumerateVertices on P and Q): C(m+n, m) +
// C(m+n, n) square solves, refused with gig::Error beyond options.max_subsets
// per polytope. A second method for tests, and the fallback above.
std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibriaBySubsets(
    const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const VertexOptions& options = {});

}  // namespace gig::finite
