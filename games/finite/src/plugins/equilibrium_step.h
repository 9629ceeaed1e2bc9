// The one step of a top-game concept that computes equilibria of a bimatrix
// game instead of letting the players respond (all-equilibria,
// lemke-howson): the players, which must be finite-players, are moved to
// their strategies in the equilibrium the concept chose, and the step is
// recorded with what it found.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gig/concept.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/finite_game.h"
#include "gig/memory_estimate.h"
#include "gig/plugin.h"

namespace gig::finite {

// What a concept found, for EquilibriumStep.
struct EquilibriumFinding {
  std::optional<BimatrixEquilibrium> chosen;  // none: nobody moves
  Json first_details = Json::object();        // merged into the first move's details
  Json every_details = Json::object();        // merged into every move's details
  std::string method;                         // each move's solver_message
};

// {profile: {<player>: {<action>: p}}, payoffs: {<player>: u}} of e.
Json EquilibriumJson(const NamedGame& g, const BimatrixEquilibrium& e);

// The game player each of `players` controls (a finite-player controls one);
// throws gig::Error naming `plugin` otherwise.
std::vector<int> ControlledGamePlayers(const NamedGame& game, const std::vector<PlayerNode>& players,
                                       const char* plugin);

// Step 0 recorded, the events before step 1 applied, find() called, every
// player moved to its strategy in finding.chosen, the events after step 1
// applied and step 1 recorded. Throws gig::Error naming `plugin` when a
// player does not control exactly one game player (use finite-player). The
// run converges when the state is then an equilibrium (NashConv ≤ 1e-9 of
// the sum of the players' payoff ranges, best_reply.h).
RunOutcome EquilibriumStep(const FiniteGame& game, const char* plugin,
                           std::vector<PlayerNode>& players, State& state,
                           const EventSchedule& events, RunObserver& observer,
                           const std::function<EquilibriumFinding()>& find);

// Throws ConfigError at `game.concept` (the concept's section `ctx`) when
// what the process holds (the game's tables included) and `work` (the
// concept's working set, gig/finite/memory_plan.h) exceed the memory limit.
// The engine's own check at composition does not count concepts.
void RequireConceptMemory(const CreateContext& ctx, MemoryPlan work);

}  // namespace gig::finite
