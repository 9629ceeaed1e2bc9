// Which robot an event hits: one given by id, or `max-degree`, the paper's
// rule for the spoofed robot (§4.D): the robot of largest weighted degree
// Σⱼ wᵢⱼ in the network at the event's start, optionally among one layer's
// robots; lost robots are never chosen; ties go to the first robot in the
// model's order.
//
// Keys (of the event's section): robot (an id such as uav.1, or max-degree),
// layer (with max-degree only: the layer to choose in).
#pragma once

#include "gig/mas/mas_game.h"
#include "gig/params.h"

namespace gig::mas {

class RobotChoice {
 public:
  // Validates `robot` and `layer` of `params` against the model.
  RobotChoice(const MasGame& game, const Params& params);

  // The robot chosen at `state`; −1 when no candidate is left.
  int Choose(const Model& model, const MasState& state) const;
  // Throws ConfigError when `state` leaves no robot to choose.
  void CheckAvailable(const Model& model, const MasState& state, int step) const;
  bool fixed() const { return robot_ >= 0; }
  int robot() const { return robot_; }

  static void AddKeys(Schema& s);

 private:
  Params params_;
  int robot_ = -1;  // the robot given by id, −1 for max-degree
  int layer_ = -1;  // max-degree among this layer (−1: every robot)
};

}  // namespace gig::mas
