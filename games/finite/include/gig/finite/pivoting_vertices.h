// The vertices of a best-response polytope S = {z ∈ ℝᵈ : z ≥ 0, M z ≤ 1},
// M (k × d) with positive entries (gig/finite/best_response_polytope.h: S is
// bounded and 0 is a vertex), by pivoting instead of trying every subset of
// constraints (gig/finite/polytope_vertices.h).
//
// With slacks s = 1 − M z, S is {w = (z, s) ≥ 0 : [M I] w = 1}; a basis is a
// set of k of the d + k variables, a vertex its basic solution. Degenerate
// vertices (more than d zero variables) have several bases; the
// lexicographic rule (perturbing the right-hand side to 1 + (ε, ε², …, εᵏ))
// makes the bases it visits those of a simple polytope S(ε) whose vertices
// tend to S's as ε → 0: every lexicographically feasible basis has exactly
// one neighbour per entering variable (the lexicographic minimum of the
// ratio test) and their graph, the graph of S(ε), is connected. A search
// from the all-slack basis (z = 0) over that graph, remembering the bases
// seen, reaches every vertex of S (Avis & Fukuda's reverse search walks the
// same graph without the memory; lrs does so in exact arithmetic). An edge
// of that graph is ratio-tested from one end only: the basis it reaches
// remembers that the reverse pivot leads back (S(ε) is simple). Each
// basis is solved afresh from the original M (an LU of its k × k columns),
// so rounding does not accumulate along the search.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gig/finite/bitset_table.h"

namespace gig::finite {

struct PivotedVertices {
  // One label set per vertex (bit ℓ for label ℓ), each vertex once.
  BitsetTable labels{1};
  // Lexicographically feasible bases visited (≥ the vertices; equal in a
  // nondegenerate polytope).
  std::size_t bases = 0;
};

// Every vertex of S by its labels: z_i = 0 carries label_of[i] (i < d), row r
// of M tight carries label_of[d + r]; a variable or row is tight when it is
// within tolerance of 0 relative to its terms' size (as in
// gig/finite/polytope_vertices.h). label_of has d + k distinct entries in
// [0, label_count). Throws gig::Error unless every entry of M is positive and
// finite; checks for a stop request (gig/stopping.h) as it goes.
PivotedVertices EnumerateVerticesByPivoting(const Eigen::MatrixXd& m,
                                            const std::vector<int>& label_of, int label_count,
                                            double tolerance = 1e-9);

}  // namespace gig::finite
