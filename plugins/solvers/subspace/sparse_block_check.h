// The eigenvalue check of a large LMI block without dense n×n work, for
// blocks of the form F(y) = S(y) + γ11ᵀ with S(y) = S0 + Σᵢ yᵢFᵢ sparse (the
// operator's Lᵉ(t) + γ11ᵀ − αI): the lowest eigenpairs by Lanczos on
// (F(y) − σI)⁻¹ (a sparse LDLᵀ of S(y) − σI, positive definite for σ below
// Gershgorin's bound, and Sherman–Morrison for the rank one), and the
// certificate λ_min(F(y)) ≥ −ε by the inertia of a sparse LDLᵀ of S(y) + εI
// and the bordered form of the rank one (docs/model.md §2b). Every answer
// may be "undecided": the caller then checks the block densely.
#pragma once

#include <Eigen/Dense>
#include <optional>

#include "gig/convex_program.h"
#include "lowest_eigenpairs.h"

namespace gig::sdp {

// F0 = base + γ11ᵀ, base sparse; γ ≥ 0.
struct SparseRankOneBlock {
  SparseMatrix base;
  double gamma = 0.0;
};

// The split of a block's constant, with γ the most frequent off-diagonal
// entry of its first column; none when base would have more than
// `max_density`·n² entries or γ < 0.
std::optional<SparseRankOneBlock> SplitSparseRankOne(const LmiBlock& block, double max_density);

// S(y) = base + Σᵢ yᵢFᵢ.
SparseMatrix SparsePartAt(const SparseRankOneBlock& split, const LmiBlock& block,
                          const Eigen::VectorXd& y);

// Whether λ_min(S + γ11ᵀ) ≥ −eps, by inertia; none when undecided (the
// factorisation failed, a pivot or the bordered term is too close to zero to
// trust its sign).
std::optional<bool> HoldsAbove(const SparseMatrix& s, double gamma, double eps);

// The q lowest eigenpairs of S + γ11ᵀ (ascending); none when Lanczos does
// not converge or the factorisation fails.
std::optional<Eigenpairs> LowestSparseEigenpairs(const SparseMatrix& s, double gamma, int q);

}  // namespace gig::sdp
