#include "nash/nash.h"

#include <algorithm>
#include <deque>
#include <limits>

namespace gig::concepts {

RunOutcome Nash::Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                     const EventSchedule& events, RunObserver& observer) {
  RunOutcome outcome;
  int longest = 1;
  for (const auto& p : players) longest = std::max(longest, p.period);
  // history[h] = state at step k − h (h = 0 is the current step).
  std::deque<std::unique_ptr<State>> history;
  history.push_front(state.Clone());
  // What each player left behind at its last update, and how far it moved:
  // a due player whose last move was within tolerance and who finds the
  // state as it left it would solve the same problem again, so it stays.
  std::vector<std::unique_ptr<State>> left_behind(players.size());
  std::vector<double> last_move(players.size(), 0.0);
  auto unchanged_over = [&](int period) {
    if (static_cast<int>(history.size()) <= period) return false;
    return history[0]->DistanceTo(*history[period]) <= tolerance_;
  };
  observer.OnStep(0, state, {});

  for (int k = 1; k <= max_steps_; ++k) {
    events.Apply(k, EventPhase::kBeforeUpdates, state);
    std::vector<MoveRecord> moves;
    std::vector<size_t> due;
    for (size_t p = 0; p < players.size(); ++p)
      if (k % players[p].period == 0) due.push_back(p);
    auto respond = [&](size_t p, const State& view) {
      MoveRecord rec;
      rec.player = players[p].name;
      if (left_behind[p] && last_move[p] <= tolerance_ &&
          view.DistanceTo(*left_behind[p]) <= tolerance_) {
        rec.skipped = true;
        return rec;
      }
      rec.response = players[p].subgame->Respond(players[p], view, solver);
      if (!IsUsable(rec.response.solve.status)) ++outcome.solver_failures;
      if (safeguard_.enabled && sequential_)
        GuardMoves(*game_, {&rec}, {players[p].follower_object()}, view, safeguard_.max_halvings);
      // A failed solve proves nothing about a fixed point: solve again next time.
      last_move[p] = !IsUsable(rec.response.solve.status)
                         ? std::numeric_limits<double>::infinity()
                         : (rec.response.move ? rec.response.move->Size() : 0.0);
      return rec;
    };
    if (sequential_) {
      for (size_t p : due) {
        MoveRecord rec = respond(p, state);
        if (rec.response.move) rec.response.move->ApplyTo(state);
        if (!rec.skipped) left_behind[p] = state.Clone();
        moves.push_back(std::move(rec));
      }
    } else {
      const std::unique_ptr<State> view = state.Clone();
      for (size_t p : due) moves.push_back(respond(p, *view));
      if (safeguard_.enabled) {
        std::vector<MoveRecord*> recs;
        std::vector<const Follower*> followers;
        for (size_t q = 0; q < due.size(); ++q) {
          recs.push_back(&moves[q]);
          followers.push_back(players[due[q]].follower_object());
        }
        GuardMoves(*game_, recs, followers, *view, safeguard_.max_halvings);
        for (size_t q = 0; q < due.size(); ++q)
          if (!moves[q].skipped && IsUsable(moves[q].response.solve.status))
            last_move[due[q]] = moves[q].response.move ? moves[q].response.move->Size() : 0.0;
      }
      for (const auto& rec : moves)
        if (rec.response.move) rec.response.move->ApplyTo(state);
      for (size_t q = 0; q < due.size(); ++q)
        if (!moves[q].skipped) left_behind[due[q]] = state.Clone();
    }
    events.Apply(k, EventPhase::kAfterUpdates, state);
    history.push_front(state.Clone());
    if (static_cast<int>(history.size()) > longest + 1) history.pop_back();
    outcome.steps = k;
    observer.OnStep(k, state, moves);

    bool fixed = k > longest && !events.PendingAfter(k);
    for (const auto& p : players) fixed = fixed && unchanged_over(p.period);
    if (fixed) {
      outcome.converged = true;
      break;
    }
  }
  return outcome;
}

Schema Nash::ParamSchema() {
  auto schedule = std::make_shared<Schema>();
  schedule->Enum("order", {"sequential", "simultaneous"},
                 "sequential: due players update in config order; simultaneous: all at once")
      .Default("sequential");
  schedule->Double("tolerance", "κ: a fixed point when no robot moves more than this").Default(1e-6).Min(0.0);
  // Bounded so that the step counter cannot wrap and a typo cannot ask for years.
  schedule->Int("max_steps", "the most steps to run").Default(70).Min(1).Max(1000000);
  schedule->Bool("safeguard",
                 "accept a step only if no mover's true robust value (the game's value under "
                 "its anticipated follower's best response) decreases; else shrink it")
      .Default(false);
  schedule->Int("safeguard_halvings", "how many times the safeguard halves a step before the "
                                      "movers stay").Default(4).Min(0).Max(60);
  Schema s;
  s.Object("schedule", schedule, "when players update and when the run stops")
      .DefaultNode(YAML::Load("{}"));
  return s;
}

}  // namespace gig::concepts
