#include "pure_nash_concept.h"

#include "finite_player.h"  // GamePlayerNamed

#include "gig/text.h"

namespace gig::finite {

std::string PureNashConcept::RuleName() const {
  if (favour_ < 0) return "the first (no favour)";
  return std::string(ToString(rule_)) + " for " + game_->named().players[favour_];
}

RunOutcome PureNashConcept::Run(std::vector<PlayerNode>& players, State& state, Solver&,
                                const EventSchedule& events, RunObserver& observer) {
  const NamedGame& g = game_->named();
  const std::vector<int> among = ControlledGamePlayers(g, players, "pure-nash");
  RunOutcome outcome;
  observer.OnStep(0, state, {});
  events.Apply(1, EventPhase::kBeforeUpdates, state);
  const MixedProfile now = AsFinite(state, "pure-nash").profile();
  const std::vector<std::vector<int>> found = PureEquilibriaAmong(g.game, now, among);
  const std::optional<SelectedEquilibrium> chosen =
      SelectPureEquilibrium(g.game, now, among, favour_, rule_);

  Json list = Json::array();
  for (std::size_t k = 0; k < found.size() && k < 100; ++k) {
    Json profile = Json::object();
    for (std::size_t i = 0; i < among.size(); ++i)
      profile[g.players[among[i]]] = g.actions[among[i]][found[k][i]];
    Json e{{"profile", profile}};
    if (favour_ >= 0)
      e["favoured_value"] = ExpectedPayoffs(g.game, WithPureActions(now, among, found[k]))[favour_];
    list.push_back(e);
  }
  Json selected = Json::object();
  if (chosen)
    for (std::size_t i = 0; i < among.size(); ++i)
      selected[g.players[among[i]]] = g.actions[among[i]][chosen->actions[i]];

  std::vector<MoveRecord> moves;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const int p = among[i];
    MoveRecord rec;
    rec.player = players[i].name;
    Response& r = rec.response;
    if (i == 0) r.details["equilibria"] = list;
    r.details["equilibria_found"] = found.size();
    r.details["rule"] = RuleName();
    if (chosen) {
      r.details["selected"] = selected;
      r.solve.status = SolveStatus::kOptimal;
      r.solve.solver_code = 0;
      r.solve.solver_message = "enumeration of pure profiles (no solver)";
      const Eigen::VectorXd to = Eigen::VectorXd::Unit(g.game.num_actions(p), chosen->actions[i]);
      r.move = std::make_shared<StrategyMove>(p, g.players[p], g.actions[p], now[p], to);
      r.value = ExpectedPayoffs(g.game, WithPureActions(now, among, chosen->actions))[p];
    } else {
      r.solve.status = SolveStatus::kInfeasible;
      r.solve.solver_message = "no pure equilibrium among the game's players (enumeration of " +
                               std::string("pure profiles)");
      ++outcome.solver_failures;
    }
    moves.push_back(std::move(rec));
  }
  for (const MoveRecord& rec : moves)
    if (rec.response.move) rec.response.move->ApplyTo(state);
  events.Apply(1, EventPhase::kAfterUpdates, state);
  outcome.steps = 1;
  observer.OnStep(1, state, moves);
  outcome.converged = chosen.has_value();
  return outcome;
}

Schema PureNashConcept::ParamSchema() {
  Schema s;
  s.String("favour",
           "the player for whom the equilibrium is selected, e.g. the players' leader (\"\": none, "
           "the lexicographically first equilibrium)")
      .Default("");
  s.Enum("select", {"optimistic", "pessimistic"},
         "with favour: the pure equilibrium best (optimistic) or worst (pessimistic) for it; "
         "equal values to the lexicographically first profile (absent: optimistic)");
  return s;
}

std::unique_ptr<PluginObject> PureNashConcept::Create(const CreateContext& ctx) {
  const FiniteGame& game = RequireFinite(ctx, "pure-nash");
  const NamedGame& g = game.named();
  int favour = -1;
  if (const std::string f = ctx.params.GetString("favour"); !f.empty()) {
    favour = GamePlayerNamed(ctx.params, "favour", f, g);
  } else if (ctx.params.Has("select")) {
    throw ctx.params.Error("select", "select applies with favour: <player> (whose best or worst "
                                     "equilibrium is selected)");
  }
  const EquilibriumRule rule = ctx.params.Has("select") && ctx.params.GetString("select") == "pessimistic"
                                   ? EquilibriumRule::kPessimistic
                                   : EquilibriumRule::kOptimistic;
  return std::make_unique<PureNashConcept>(std::static_pointer_cast<const FiniteGame>(ctx.game),
                                           favour, rule);
}

}  // namespace gig::finite
