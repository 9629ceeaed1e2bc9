// All extreme Nash equilibria of a bimatrix game, degenerate games included.
//
// The vertices of the best-response polytopes P and Q
// (gig/finite/best_response_polytope.h) are enumerated by brute force
// (gig/finite/polytope_vertices.h), each with its full set of tight
// constraints (its labels); every pair of nonzero vertices (x, y) whose
// labels together cover all m + n is an extreme equilibrium, and every
// extreme equilibrium is such a pair (Avis, Rosenberg, Savani & von Stengel,
// "Enumeration of Nash equilibria for two-player games", Economic Theory 42,
// 2010). In a nondegenerate game this is support enumeration; in a degenerate
// one a vertex has more than d labels and pairs with every vertex of a face
// of the other polytope, each pair listed. This is the set lrsnash prints.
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

// Every extreme equilibrium once, ordered by the row vertex then the column
// vertex (in the order the enumeration finds them). Throws gig::Error on
// invalid payoffs or when a polytope has more constraint subsets than
// options.max_subsets (C(m+n, m) for P, C(m+n, n) for Q).
std::vector<BimatrixEquilibrium> EnumerateExtremeEquilibria(const Eigen::MatrixXd& a,
                                                            const Eigen::MatrixXd& b,
                                                            const VertexOptions& options = {});

}  // namespace gig::finite
