// What the finite family will hold at its peak, estimated from the game's
// size before anything large is built (gig/memory_estimate.h): the payoff
// tables, and the working set of each algorithm. The constants are counted
// from the data structures and checked against peak resident memory
// (docs/finite.md, "Memory").
#pragma once

#include <cstddef>
#include <vector>

#include "gig/memory_estimate.h"

namespace gig::finite {

// Above this many payoffs in all (players × pure profiles), run.json's
// `model` holds the tables' digest instead of the tables (FiniteGame::DescribeModel).
inline constexpr std::size_t kMaxRecordedPayoffs = 10000;

// The dense tables of a game with these action counts: one double per
// player and pure profile (checked before a table is generated).
MemoryPlan TableMemory(const std::vector<int>& action_counts);

// Lemke–Howson on an m × n bimatrix game (gig/finite/lemke_howson.h): A and
// B as matrices, one of them normalised while a tableau is built, and the
// two tableaux of m + n + 1 columns.
MemoryPlan LemkeHowsonMemory(int m, int n);

// Every extreme equilibrium of an m × n game (gig/finite/equilibrium_enumeration.h):
// for each of P and Q, the bases its search visits and the label sets of its
// vertices, at most min(C(m+n, d), the upper bound theorem's count for a
// d-polytope with m + n facets) each; and one equilibrium per vertex of the
// smaller polytope (exact for a nondegenerate game), its two vertices solved,
// as vectors and as recorded JSON.
MemoryPlan EnumerationMemory(int m, int n);

// One strong Stackelberg commitment LP with m leader and n follower actions
// (gig/finite/stackelberg_commitment.h), held while it is solved: the pair
// game, its normalised copy, the LP's rows, the interior-point solver's
// Schur complement and the polishing's dense rows and SVD.
MemoryPlan CommitmentMemory(int m, int n);

// The upper bound theorem (McMullen 1970): the most vertices a
// d-dimensional polytope with k facets can have (saturating at SIZE_MAX).
std::size_t MostVertices(int d, int k);

}  // namespace gig::finite
