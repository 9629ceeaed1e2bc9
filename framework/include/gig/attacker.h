// The Attacker interface: a follower whose best response a leader anticipates,
// and an adversary whose best response to a state can be asked for.
#pragma once

#include <memory>
#include <vector>

#include "gig/game.h"

namespace gig {

// How a leader takes its follower into account: against the follower's
// action set (Actions: all at once or as scenarios) or through its reaction
// (gig/reaction.h). Leaders, followers and subgame concepts declare which
// they support, so that a mismatch is a config error at composition.
enum class Anticipation { kActionSet, kReaction };
// "its action set (anticipation: scenarios or enumerate)", "its reaction
// (anticipation: reaction)": the stackelberg concept's names for them.
const char* ToString(Anticipation anticipation);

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
  // Whether a leader may anticipate this follower that way. The default:
  // through its action set only.
  virtual bool Offers(Anticipation anticipation) const {
    return anticipation == Anticipation::kActionSet;
  }
};

}  // namespace gig
