#include "all_equilibria.h"

#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/polytope_vertices.h"

namespace gig::finite {

RunOutcome AllEquilibria::Run(std::vector<PlayerNode>& players, State& state, Solver&,
                              const EventSchedule& events, RunObserver& observer) {
  const NamedGame& g = game_->named();
  // The game player each player controls (StateControl of a finite-player).
  std::vector<int> controlled;
  for (const PlayerNode& p : players) {
    const int index = p.control && p.control->Controls().size() == 1
                          ? g.PlayerIndex(p.control->Controls().front())
                          : -1;
    if (index < 0)
      throw Error("all-equilibria: player '" + p.name +
                  "' does not control one player of the game (use finite-player)");
    controlled.push_back(index);
  }
  RunOutcome outcome;
  observer.OnStep(0, state, {});
  events.Apply(1, EventPhase::kBeforeUpdates, state);
  const std::vector<BimatrixEquilibrium> found =
      EnumerateExtremeEquilibria(g.game.RowPayoffs(), g.game.ColumnPayoffs());
  Json list = Json::array();
  for (const BimatrixEquilibrium& e : found)
    list.push_back(Json{{"profile",
                         {{g.players[0], StrategyJson(g.actions[0], e.row)},
                          {g.players[1], StrategyJson(g.actions[1], e.column)}}},
                        {"payoffs", {{g.players[0], e.row_payoff}, {g.players[1], e.column_payoff}}}});

  const MixedProfile& now = AsFinite(state, "all-equilibria").profile();
  std::vector<MoveRecord> moves;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const int p = controlled[i];
    MoveRecord rec;
    rec.player = players[i].name;
    Response& r = rec.response;
    r.solve.status = SolveStatus::kOptimal;
    r.solve.solver_code = 0;
    r.solve.solver_message = "vertex enumeration (no solver)";
    if (i == 0) r.details["equilibria"] = list;
    r.details["equilibria_found"] = found.size();
    if (!found.empty()) {
      const BimatrixEquilibrium& first = found.front();
      r.move = std::make_shared<StrategyMove>(p, g.players[p], g.actions[p], now[p],
                                              p == 0 ? first.row : first.column);
      r.value = p == 0 ? first.row_payoff : first.column_payoff;
    }
    moves.push_back(std::move(rec));
  }
  for (const MoveRecord& rec : moves)
    if (rec.response.move) rec.response.move->ApplyTo(state);
  events.Apply(1, EventPhase::kAfterUpdates, state);
  outcome.steps = 1;
  observer.OnStep(1, state, moves);
  outcome.converged = game_->Value(state) <= 1e-9;
  return outcome;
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
  const std::size_t subsets = std::max(BinomialSaturating(m + n, m), BinomialSaturating(m + n, n));
  if (subsets > VertexOptions{}.max_subsets)
    throw error("a " + std::to_string(m) + "×" + std::to_string(n) +
                " game is too large to enumerate (" + std::to_string(subsets) +
                " constraint subsets per polytope, at most " +
                std::to_string(VertexOptions{}.max_subsets) + ")");
  return std::make_unique<AllEquilibria>(std::static_pointer_cast<const FiniteGame>(ctx.game));
}

}  // namespace gig::finite
