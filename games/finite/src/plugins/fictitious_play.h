// Fictitious play as the top game's dynamics (plugin "fictitious-play"):
// the state holds the empirical frequencies of play, the start counting as
// the first play. At step k every player best-responds (through its own
// subgame) to the others' frequencies and its frequency moves 1/(k + 1) of
// the way towards its reply: x ← x + (BR(x) − x)/(k + 1), i.e. the average
// of the k + 1 plays (each move scaled, gig::ScalableMove). All players move
// together (simultaneous), every step (a period other than 1 is an error).
// NashConv of the frequencies (the game's value) is recorded at every step;
// the run converges when it is ≤ `tolerance`, else it stops at `max_steps`.
//
//   game: {concept: fictitious-play, schedule: {tolerance: 1e-3, max_steps: 1000}, players: ...}
#pragma once

#include <memory>

#include "gig/concept.h"
#include "gig/plugin.h"

namespace gig::finite {

class FictitiousPlay : public DynamicsConcept {
 public:
  FictitiousPlay(std::shared_ptr<const Game> game, double tolerance, int max_steps)
      : game_(std::move(game)), tolerance_(tolerance), max_steps_(max_steps) {}
  RunOutcome Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                 const EventSchedule& events, RunObserver& observer) override;
  int StepLimit() const override { return max_steps_; }

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Game> game_;
  double tolerance_;
  int max_steps_;
};

}  // namespace gig::finite
