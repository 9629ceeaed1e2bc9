#include "fictitious_play.h"

#include "gig/finite/finite_game.h"

namespace gig::finite {

RunOutcome FictitiousPlay::Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                               const EventSchedule& events, RunObserver& observer) {
  for (const PlayerNode& p : players)
    if (p.period != 1)
      throw Error("fictitious-play: every player plays every round; player '" + p.name +
                  "' has period " + std::to_string(p.period));
  RunOutcome outcome;
  observer.OnStep(0, state, {});
  if (game_->Value(state) <= tolerance_ && !events.PendingAfter(0)) {
    outcome.converged = true;
    return outcome;
  }
  for (int k = 1; k <= max_steps_; ++k) {
    events.Apply(k, EventPhase::kBeforeUpdates, state);
    const std::unique_ptr<State> view = state.Clone();
    const double weight = 1.0 / (k + 1);
    std::vector<MoveRecord> moves;
    for (PlayerNode& p : players) {
      MoveRecord rec;
      rec.player = p.name;
      rec.response = p.subgame->Respond(p, *view, solver);
      if (!IsUsable(rec.response.solve.status)) {
        ++outcome.solver_failures;
        rec.response.move = ScaledOrStay(rec.response.move, 0.0);
      } else if (rec.response.move) {
        std::shared_ptr<const Move> step = ScaledOrStay(rec.response.move, weight);
        if (!step)
          throw Error("fictitious-play: player '" + p.name +
                      "' makes moves that cannot be scaled (gig::ScalableMove), so its "
                      "frequencies cannot be averaged");
        rec.response.move = std::move(step);
      }
      rec.response.details["fictitious_play_weight"] = weight;
      moves.push_back(std::move(rec));
    }
    for (const MoveRecord& rec : moves)
      if (rec.response.move) rec.response.move->ApplyTo(state);
    events.Apply(k, EventPhase::kAfterUpdates, state);
    outcome.steps = k;
    observer.OnStep(k, state, moves);
    if (game_->Value(state) <= tolerance_ && !events.PendingAfter(k)) {
      outcome.converged = true;
      break;
    }
  }
  return outcome;
}

Schema FictitiousPlay::ParamSchema() {
  auto schedule = std::make_shared<Schema>();
  schedule->Double("tolerance", "converged when the frequencies' NashConv is at most this")
      .Default(1e-3)
      .Min(0.0);
  schedule->Int("max_steps", "the most rounds to play").Default(1000).Min(1).Max(1000000);
  Schema s;
  s.Object("schedule", schedule, "when the run stops").DefaultNode(YAML::Load("{}"));
  return s;
}

std::unique_ptr<PluginObject> FictitiousPlay::Create(const CreateContext& ctx) {
  RequireFinite(ctx, "fictitious-play");
  const Params s = ctx.params.Child("schedule");
  return std::make_unique<FictitiousPlay>(ctx.game, s.GetDouble("tolerance"),
                                          s.GetInt("max_steps"));
}

}  // namespace gig::finite
