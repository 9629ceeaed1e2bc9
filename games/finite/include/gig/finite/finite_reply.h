// A finite follower's action: one pure reply of one game player.
#pragma once

#include <string>

#include "gig/game.h"

namespace gig::finite {

class FiniteReply : public Action {
 public:
  FiniteReply(int player, int action, std::string player_name, std::string action_name)
      : player_(player), action_(action), player_name_(std::move(player_name)),
        action_name_(std::move(action_name)) {}
  Json ToJson() const override { return Json{{"player", player_name_}, {"action", action_name_}}; }
  int player() const { return player_; }
  int action() const { return action_; }

 private:
  int player_, action_;
  std::string player_name_, action_name_;
};

}  // namespace gig::finite
