// A robot lost (plugin "robot-failure"): at step `start`, before the players'
// updates, the robot leaves the network for good: its links vanish and the
// game goes on with the others (λ₂, the operators' programs and the attackers
// all see the n − 1 robots left). It takes no duration.
#pragma once

#include "gig/event.h"
#include "gig/mas/mas_game.h"
#include "robot_choice.h"

namespace gig::mas {

class RobotFailure : public Event {
 public:
  RobotFailure(std::shared_ptr<const Game> game, const Params& params);
  void Apply(int step, EventPhase phase, State& state) override;
  void Preflight(State& state) const override;
  Json Targets() const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Game> game_;
  const MasGame& mas_;
  EventWindow window_;
  RobotChoice choice_;
  int robot_ = -1;
};

}  // namespace gig::mas
