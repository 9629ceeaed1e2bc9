// Stackelberg security games (Kiekintveld, Jain, Tsai, Pita, Ordóñez & Tambe,
// "Computing optimal randomized resource allocations for massive security
// games", AAMAS 2009): a defender with r identical resources, each covering
// one of T targets; an attacker who sees the defender's mixed allocation and
// attacks one target. The payoffs of an attack on target t depend only on
// whether t is covered.
//
// Two solutions that must agree: the normal form (defender pure strategies
// are the C(T, r) sets of r covered targets) solved by StrongStackelberg, and
// the compact coverage LPs of Kiekintveld et al., one per attacked target t,
// over the coverage probabilities c ∈ [0, 1]ᵀ with Σ c = r:
//     maximise  c_t Ud_c(t) + (1 − c_t) Ud_u(t)
//     s.t.      Ua(t') ≤ Ua(t) for every t'  (t is a best reply),
// Ua(t) = c_t Ua_c(t) + (1 − c_t) Ua_u(t). Every such c is the marginal of a
// distribution over r-sets (Korzhyk, Conitzer & Parr, AAAI 2010), which is
// why the two agree.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/finite/normal_form.h"
#include "gig/finite/stackelberg_commitment.h"
#include "gig/solver.h"

namespace gig::finite {

struct SecurityTarget {
  double defender_covered = 0, defender_uncovered = 0;
  double attacker_covered = 0, attacker_uncovered = 0;
};

struct SecurityGame {
  std::vector<SecurityTarget> targets;
  int resources = 1;
};

// Throws gig::Error unless there are ≥ 1 targets, 0 ≤ resources ≤ targets and
// every payoff is finite.
void ValidateSecurityGame(const SecurityGame& game);

// The defender's pure strategies: every set of `resources` targets, as
// increasing target lists, in lexicographic order.
std::vector<std::vector<int>> DefenderAllocations(const SecurityGame& game);

// The normal form: row = allocation (DefenderAllocations order), column =
// attacked target. Throws gig::Error above 20000 allocations.
NormalFormGame SecurityNormalForm(const SecurityGame& game);

struct SecurityCommitment {
  Eigen::VectorXd coverage;  // c_t, the probability that target t is covered
  int attacked_target = -1;
  double defender_value = 0, attacker_value = 0;
  std::vector<FollowerReplyLp> lps;  // one per attacked target (leader_strategy = coverage)
};

// The compact coverage LPs above, solved by `solver`; statuses are handled as
// in StrongStackelberg.
SecurityCommitment SolveSecurityGameCompact(const SecurityGame& game, ConicSolver& solver);

}  // namespace gig::finite
