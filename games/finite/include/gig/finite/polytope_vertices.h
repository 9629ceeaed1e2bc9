// The vertices of a bounded polyhedron {z ∈ ℝᵈ : G z ≤ h} by brute force:
// every d-subset of the constraints whose rows are linearly independent is
// solved as equations, and the point is kept when it satisfies all the
// others. A vertex has d independent tight constraints, so each vertex is
// found (several times when it is degenerate, i.e. more than d constraints
// are tight); vertices are told apart by their full sets of tight
// constraints, which is exact where coordinates would need a tolerance.
// Cost: C(rows, d) d×d solves — meant for small polytopes (see docs/finite.md).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <optional>
#include <vector>

namespace gig::finite {

struct PolytopeVertex {
  Eigen::VectorXd point;
  std::vector<int> tight;  // every constraint tight at point, increasing
};

struct VertexOptions {
  // A constraint is tight when |hᵢ − gᵢz| ≤ tolerance·(|hᵢ| + ‖gᵢ‖₁‖z‖∞) and
  // violated when hᵢ − gᵢz is below minus that: relative to the size the
  // terms can have, so that the test does not depend on the scale of a row
  // and a coordinate that should be 0 but is 1e-17 still counts as tight.
  double tolerance = 1e-9;
  // d-subsets to try at most; more throws gig::Error before any work.
  std::size_t max_subsets = 3'000'000;
};

// Every vertex, in the order first found (lexicographic order of the
// subsets). The polyhedron should be bounded; unbounded directions are not
// detected (they have no vertices to report).
std::vector<PolytopeVertex> EnumerateVertices(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
                                              const VertexOptions& options = {});

// The vertex whose tight constraints are `tight` (increasing), computed as
// EnumerateVertices computes it: from the first d-subset of `tight` in
// lexicographic order whose rows are independent (the same rank check), so
// the same point to the last bit and the same tight set, recomputed from the
// point. `subset` is that d-subset: EnumerateVertices lists vertices in the
// lexicographic order of their subsets. nullopt when `tight` holds no
// independent d-subset or its point is not a feasible vertex.
struct SolvedVertex {
  PolytopeVertex vertex;
  std::vector<int> subset;
};
std::optional<SolvedVertex> SolveVertex(const Eigen::MatrixXd& g, const Eigen::VectorXd& h,
                                        const std::vector<int>& tight,
                                        const VertexOptions& options = {});

// C(n, k), saturating at SIZE_MAX.
std::size_t BinomialSaturating(int n, int k);

}  // namespace gig::finite
