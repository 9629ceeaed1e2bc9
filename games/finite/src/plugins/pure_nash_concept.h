// The pure Nash equilibria of a finite game node, by enumeration (plugin
// "pure-nash"): one step that enumerates every pure profile of the node's
// players (finite-players), the game's other players keeping their current
// mixed strategies, keeps the equilibria (gig/finite/pure_equilibria.h) and
// moves every player to its action in the one `select` picks for `favour`:
// optimistic the best for it, pessimistic the worst, equal values (to the
// tie tolerance) to the lexicographically first profile (the node's first
// player's action most significant); without `favour`, the first. It is the
// follower game of a leader over several followers (the leader's finite
// decisions are enumerated, or its commitment solved by finite-leader):
//
//   follower: {concept: pure-nash, favour: L, select: optimistic, players: [...]}
//
// When the node's game has no pure equilibrium nobody moves, each player's
// update is recorded as infeasible ("no pure equilibrium"), and the play
// counts those as solver failures: a leader never chooses a decision after
// which its followers have no pure equilibrium. Recorded in each move's
// details: equilibria_found, selected ({player: action}), rule; in the first
// move's, equilibria (up to 100, each {profile, favoured_value}). No solver
// is used.
#pragma once

#include <memory>
#include <string>

#include "gig/concept.h"
#include "gig/finite/finite_game.h"
#include "gig/finite/pure_equilibria.h"
#include "gig/plugin.h"
#include "equilibrium_step.h"  // ControlledGamePlayers

namespace gig::finite {

class PureNashConcept : public DynamicsConcept {
 public:
  PureNashConcept(std::shared_ptr<const FiniteGame> game, int favour, EquilibriumRule rule)
      : game_(std::move(game)), favour_(favour), rule_(rule) {}
  RunOutcome Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                 const EventSchedule& events, RunObserver& observer) override;
  int StepLimit() const override { return 1; }

  int favour() const { return favour_; }  // −1: none
  EquilibriumRule rule() const { return rule_; }
  // "optimistic for L", "the first (no favour)".
  std::string RuleName() const;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const FiniteGame> game_;
  int favour_;
  EquilibriumRule rule_;
};

}  // namespace gig::finite
