#include "equilibrium_step.h"

#include "gig/finite/best_reply.h"
#include "gig/text.h"

namespace gig::finite {

Json EquilibriumJson(const NamedGame& g, const BimatrixEquilibrium& e) {
  return Json{{"profile",
               {{g.players[0], StrategyJson(g.actions[0], e.row)},
                {g.players[1], StrategyJson(g.actions[1], e.column)}}},
              {"payoffs", {{g.players[0], e.row_payoff}, {g.players[1], e.column_payoff}}}};
}

std::vector<int> ControlledGamePlayers(const NamedGame& g, const std::vector<PlayerNode>& players,
                                       const char* plugin) {
  std::vector<int> controlled;
  for (const PlayerNode& p : players) {
    const int index = p.control && p.control->Controls().size() == 1
                          ? g.PlayerIndex(p.control->Controls().front())
                          : -1;
    if (index < 0)
      throw Error(std::string(plugin) + ": player '" + p.name +
                  "' does not control one player of the game (use finite-player)");
    controlled.push_back(index);
  }
  return controlled;
}

RunOutcome EquilibriumStep(const FiniteGame& game, const char* plugin,
                           std::vector<PlayerNode>& players, State& state,
                           const EventSchedule& events, RunObserver& observer,
                           const std::function<EquilibriumFinding()>& find) {
  const NamedGame& g = game.named();
  const std::vector<int> controlled = ControlledGamePlayers(g, players, plugin);
  RunOutcome outcome;
  observer.OnStep(0, state, {});
  events.Apply(1, EventPhase::kBeforeUpdates, state);
  EquilibriumFinding found = find();

  const MixedProfile& now = AsFinite(state, plugin).profile();
  std::vector<MoveRecord> moves;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const int p = controlled[i];
    MoveRecord rec;
    rec.player = players[i].name;
    Response& r = rec.response;
    r.solve.status = SolveStatus::kOptimal;
    r.solve.solver_code = 0;
    r.solve.solver_message = found.method;
    // Moved into the (empty) details: they may hold every equilibrium found.
    if (i == 0) r.details = std::move(found.first_details);
    // Room first: the details grow as a vector of (const key, value) pairs,
    // which growing copies, and the first holds every equilibrium.
    if (r.details.is_object())
      r.details.get_ref<Json::object_t&>().reserve(r.details.size() + found.every_details.size());
    r.details.update(found.every_details);
    if (found.chosen) {
      const BimatrixEquilibrium& e = *found.chosen;
      r.move = std::make_shared<StrategyMove>(p, g.players[p], g.actions[p], now[p],
                                              p == 0 ? e.row : e.column);
      r.value = p == 0 ? e.row_payoff : e.column_payoff;
    }
    moves.push_back(std::move(rec));
  }
  for (const MoveRecord& rec : moves)
    if (rec.response.move) rec.response.move->ApplyTo(state);
  events.Apply(1, EventPhase::kAfterUpdates, state);
  outcome.steps = 1;
  observer.OnStep(1, state, moves);
  // An equilibrium to 1e-9 of the payoffs' scale (best_reply.h), whatever that scale.
  double scale = 0.0;
  for (int p = 0; p < g.game.num_players(); ++p) scale += PayoffRange(g.game, p);
  outcome.converged = game.Value(state) <= kTieTolerance * scale;
  return outcome;
}

void RequireConceptMemory(const CreateContext& ctx, MemoryPlan work) {
  // The game's tables are built by now: resident.
  MemoryPlan plan{{ResidentBytes(), "already held by gig, its plugins and the payoff tables"}};
  for (MemoryItem& item : work) plan.push_back(std::move(item));
  RequireMemory(plan, JoinPath(ctx.params.path(), "concept"), LineOf(ctx.params.node()["concept"]),
                ctx.params.source().file);
}

}  // namespace gig::finite
