// A Stackelberg leader over a follower that is a game (gig/game_node.h):
// the leader tries decisions, plays the subgame after each from the state it
// is given, values each end by its own CertifiableValue, and commits to the
// best. Its move is the decision followed by the subgame's play (the
// subgame's players exist in this node only, so their play is the node's
// outcome); details.subgame records the candidates and the equilibrium.
//
//   response: enumerate — every decision of gig::FiniteDecisions, in its
//     order; ties go to the first (a later decision must be better by more
//     than `tolerance` relative to max(1, |value|));
//   response: local — gig::ContinuousDecisions: cyclic coordinate search,
//     each coordinate by Newton steps on the parabola through three plays
//     (spacing 5 % of the box's side, at least 0.1 %), safeguarded by
//     keeping the best play found; exact for a value quadratic in the
//     decision, a local maximiser otherwise; at most `max_rounds` rounds.
//   response: plugin — the leader's own decision (gig::SubgameDecision,
//     solved with the solver the concept is given), then the subgame's play
//     after it as after an enumerated decision; the leader's value is where
//     that play ends (details.subgame.plugin: what the leader recorded,
//     claimed_value: the value it expected);
//   selection: dynamics — the equilibrium that the subgame's own dynamics
//     reaches from the state after the decision;
//   selection: pessimistic | optimistic — the worst (best) for the leader of
//     the ends of the subgame's plays from the state after the decision and
//     from `starts` perturbations of its players' parts (seeds seed + 1 ...,
//     the same for every decision; gig::StatePerturbation), counting the
//     plays that reached a fixed point (all plays when none did). The
//     subgame is still realised by its dynamics from the state itself.
// A candidate whose play has solver failures is never chosen (its value is
// recorded as null); when every candidate fails, the leader stays and the
// response is a failure.
#pragma once

#include <cstdint>

#include "gig/concept.h"

namespace gig::concepts {

enum class Selection { kDynamics, kPessimistic, kOptimistic };

struct LeadOptions {
  bool local = false;  // response: local (else enumerate)
  bool own = false;    // response: plugin (then `local` is not used)
  double tolerance = 1e-7;
  int max_rounds = 50;
  Selection selection = Selection::kDynamics;
  int starts = 4;        // perturbed starts (pessimistic, optimistic)
  double scale = 0.5;    // how far a start moves, in the game's units
  std::uint64_t seed = 1;
};

const char* ToString(Selection selection);

// `solver`: what a leader's own decision (response: plugin) is solved with.
Response LeadGame(const PlayerNode& leader, const State& state, const LeadOptions& options,
                  Solver* solver = nullptr);

}  // namespace gig::concepts
