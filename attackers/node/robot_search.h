// The robot attacker's optimisation: remove ψ robots of a candidate set so
// that λ₂ of the network that remains (attack_graph.h) is smallest.
//
//   ExactRobotRemoval  the optimum, by branch and bound (default) or by
//                      enumerating every ψ-subset; both return the same set.
//                      Bounds (removal_bounds.h, docs/model.md "Robot and cost
//                      attacks"): the last robot and the last pair are tested
//                      exactly against the incumbent (a Schur complement at the
//                      node), deeper levels by the concavity bound; incumbents
//                      from Rayleigh quotients of the restricted Fiedler vector.
//   GreedyRobotRemoval one robot at a time, each the exact best single removal
//                      of the network left by the previous ones.
//
// Exactly min(ψ, candidates) robots are removed (a removal can raise λ₂: a
// weakly attached robot; the budget is spent all the same). Ties: the tie rule
// of tie_rule.h on the ascending robot indices.
#pragma once

#include "attack_graph.h"

namespace gig::mas {

enum class RemovalSearch { kBranchAndBound, kEnumerate };

struct RemovalResult {
  AttackSet attack;            // robots removed (links empty)
  double value = 0.0;          // λ₂ of what remains
  int budget = 0;              // ψ asked for
  int candidates = 0;          // |robot candidates|
  int removed = 0;             // min(ψ, candidates)
  long eigen_solves = 0;       // λ₂ evaluations and node spectra
  long bound_evaluations = 0;  // Schur-complement tests (no eigen-solve)
  long nodes = 0;              // search nodes whose spectrum was computed
  long subsets = 0;            // C(candidates, removed)
  long subsets_evaluated = 0;  // whose λ₂ was computed
  long subsets_pruned = 0;     // never evaluated: a bound excluded them
};

RemovalResult ExactRobotRemoval(const AttackGraph& g, int budget,
                                RemovalSearch search = RemovalSearch::kBranchAndBound);
RemovalResult GreedyRobotRemoval(const AttackGraph& g, int budget);

const char* ToString(RemovalSearch search);

}  // namespace gig::mas
