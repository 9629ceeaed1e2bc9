#include "nash/safeguard.h"

#include <cmath>

namespace gig::concepts {

double RobustValue(const Game& game, const Follower* follower, const State& state) {
  return follower ? follower->BestResponse(state).value : game.Value(state);
}

void GuardMoves(const Game& game, const std::vector<MoveRecord*>& records,
                const std::vector<const Follower*>& followers, const State& state,
                int max_halvings) {
  std::vector<size_t> movers;
  for (size_t i = 0; i < records.size(); ++i) {
    const Response& r = records[i]->response;
    if (!records[i]->skipped && r.move && r.move->Size() > 0.0) movers.push_back(i);
  }
  if (movers.empty()) return;
  std::vector<double> before(records.size()), full(records.size()), after(records.size());
  for (size_t i : movers) before[i] = RobustValue(game, followers[i], state);

  // Values after taking every mover's move scaled by `factor`; false when a
  // move cannot be scaled.
  std::vector<std::shared_ptr<const Move>> trial(records.size());
  auto evaluate = [&](double factor) {
    for (size_t i : movers) {
      const auto& move = records[i]->response.move;
      trial[i] = factor == 1.0 ? move : ScaledOrStay(move, factor);
      if (!trial[i]) return false;
    }
    std::unique_ptr<State> next = state.Clone();
    for (size_t i : movers) trial[i]->ApplyTo(*next);
    for (size_t i : movers) after[i] = RobustValue(game, followers[i], *next);
    return true;
  };
  auto keeps_value = [&] {
    for (size_t i : movers)
      if (!(after[i] >= before[i])) return false;
    return true;
  };

  int halvings = 0;
  bool accepted = false;
  for (; halvings <= max_halvings; ++halvings) {
    if (!evaluate(std::ldexp(1.0, -halvings))) break;
    if (halvings == 0) full = after;
    if (keeps_value()) {
      accepted = true;
      break;
    }
  }
  if (!accepted) --halvings;  // the shrunk lengths that were tried
  for (size_t i : movers) {
    MoveRecord& rec = *records[i];
    const double factor = accepted ? std::ldexp(1.0, -halvings) : 0.0;
    if (accepted) {
      rec.response.move = trial[i];
    } else {
      rec.response.move = ScaledOrStay(rec.response.move, 0.0);  // null when it cannot scale: stay
      after[i] = before[i];
    }
    rec.safeguard = Json{{"robust_before", before[i]},
                         {"full_step_after", full[i]},
                         {"robust_after", after[i]},
                         {"halvings", halvings},
                         {"factor", factor},
                         {"outcome", !accepted ? "rejected" : halvings > 0 ? "shrunk" : "accepted"}};
  }
}

}  // namespace gig::concepts
