// All extreme Nash equilibria of a two-player finite game as the top game's
// "dynamics" (plugin "all-equilibria"): one step that enumerates them
// (gig/finite/equilibrium_enumeration.h: every extreme equilibrium, each
// once, degenerate games included; every equilibrium is a convex combination
// of extreme ones) and moves every player to its strategy in the first one.
// Recorded in step 1: moves[0].details.equilibria, the whole list, each
// {profile: {<player>: {<action>: p}}, payoffs: {<player>: u}}; every move's
// details.equilibria_found, the count. The players must be finite-players;
// their best responses are not used. The run "converges" when the state is
// then an equilibrium (NashConv ≤ 1e-9), i.e. when every game player has a
// player.
//
//   game: {concept: all-equilibria, players: [{name: row, plugin: finite-player}, ...]}
#pragma once

#include <memory>

#include "gig/finite/finite_game.h"
#include "gig/concept.h"
#include "gig/plugin.h"

namespace gig::finite {

class AllEquilibria : public DynamicsConcept {
 public:
  explicit AllEquilibria(std::shared_ptr<const FiniteGame> game) : game_(std::move(game)) {}
  RunOutcome Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                 const EventSchedule& events, RunObserver& observer) override;
  int StepLimit() const override { return 1; }

  static Schema ParamSchema() { return Schema(); }
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const FiniteGame> game_;
};

}  // namespace gig::finite
