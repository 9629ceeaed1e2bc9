// A GPS spoofing attack (plugin "gps-spoofing", paper §4.D): from step
// `start` for `duration` steps (absent: never detected) the robot's position
// is forced, xᵢ(k) = xᵢ(k − 1) + ε(k), applied at the start of step k before
// the players' updates (so the step-k record shows it), ε(k) from `offset`.
// Meanwhile the robot is pinned: its operator treats it as fixed and does not
// move it. At step start + duration the attack is detected: `recover: reboot`
// puts the robot back under its operator's control where it is; `restore`
// first returns it to where it was before the attack.
#pragma once

#include "gig/event.h"
#include "gig/mas/mas_game.h"
#include "offset_distribution.h"
#include "robot_choice.h"

namespace gig::mas {

class GpsSpoofing : public Event {
 public:
  GpsSpoofing(std::shared_ptr<const Game> game, const Params& params);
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
  OffsetDistribution offset_;
  bool restore_ = false;
  int robot_ = -1;
  Eigen::RowVector3d before_ = Eigen::RowVector3d::Zero();  // position before the attack
};

}  // namespace gig::mas
