// The Attacker interface: a follower whose best response a leader anticipates,
// and an adversary whose best response to a state can be asked for.
#pragma once

#include <memory>
#include <vector>

#include "gig/game.h"

namespace gig {

struct AttackResponse {
  std::shared_ptr<const Action> action;
  double value = 0.0;    // the game's value after the action (λ₂ after the cut)
  long evaluations = 0;  // work done: candidate actions evaluated (jamming: dense eigen-solves)
  Json details;          // attacker-specific figures, recorded per step (null: none)
};

class GIG_API Attacker : public PluginObject {
 public:
  ~Attacker() override;
  // Every action the attacker may take in `state` (the follower's action set
  // that a Stackelberg leader enumerates).
  virtual std::vector<std::shared_ptr<const Action>> Actions(const State& state) const = 0;
  // The attacker's best response to `state` (minimises the game's value).
  virtual AttackResponse BestResponse(const State& state) const = 0;
  // The game's value in `state` after `action` (λ₂ after that cut). Used to
  // keep only the attacks that bind at a leader's optimum as next step's warm
  // start. The default throws Error: an attacker that cannot evaluate a given
  // action gets no warm start beyond its best response.
  virtual double ValueAfter(const State& state, const Action& action) const;
};

}  // namespace gig
