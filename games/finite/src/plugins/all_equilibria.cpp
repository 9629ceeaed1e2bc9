#include "all_equilibria.h"

#include "equilibrium_step.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/memory_plan.h"

namespace gig::finite {

RunOutcome AllEquilibria::Run(std::vector<PlayerNode>& players, State& state, Solver&,
                              const EventSchedule& events, RunObserver& observer) {
  return EquilibriumStep(*game_, "all-equilibria", players, state, events, observer, [&] {
    const NamedGame& g = game_->named();
    const std::vector<BimatrixEquilibrium> found =
        EnumerateExtremeEquilibria(g.game.RowPayoffs(), g.game.ColumnPayoffs());
    EquilibriumFinding f;
    Json list = Json::array();
    for (const BimatrixEquilibrium& e : found) list.push_back(EquilibriumJson(g, e));
    f.first_details["equilibria"] = std::move(list);
    f.every_details["equilibria_found"] = found.size();
    if (!found.empty()) f.chosen = found.front();
    f.method = "vertex enumeration (no solver)";
    return f;
  });
}

std::unique_ptr<PluginObject> AllEquilibria::Create(const CreateContext& ctx) {
  const FiniteGame& game = RequireFinite(ctx, "all-equilibria");
  const NamedGame& g = game.named();
  const auto error = [&](const std::string& message) {
    return ConfigError(JoinPath(ctx.params.path(), "concept"), message,
                       LineOf(ctx.params.node()["concept"]), ctx.params.source().file);
  };
  if (g.players.size() != 2)
    throw error("all-equilibria enumerates the equilibria of two-player games; this game has " +
                std::to_string(g.players.size()) + " players");
  const int m = g.game.num_actions(0), n = g.game.num_actions(1);
  RequireConceptMemory(ctx, EnumerationMemory(m, n));
  return std::make_unique<AllEquilibria>(std::static_pointer_cast<const FiniteGame>(ctx.game));
}

}  // namespace gig::finite
