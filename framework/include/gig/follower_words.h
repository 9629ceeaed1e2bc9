// Capability of a follower (queried with dynamic_cast, like the capabilities
// of gig/follower.h): its own words for what its best response leaves,
// spoken after the game's value: "under the worst 1-link attack", "after the
// worst loss of 2 robots". gig sweep records them in sweep.json
// (`follower_words`) and the sweep figures' y labels say them ("λ₂ under
// the worst 1-link attack"). Without it, the words are made from the
// follower's declared action (ActionDeclaration::items) and its `budget`
// (docs/config.md, "Sweep files"). Optional and additive: run.json is not
// changed by it.
#pragma once

#include <string>

#include "gig/plugin_object.h"

namespace gig {

class GIG_API FollowerOutcomeWords {
 public:
  virtual ~FollowerOutcomeWords();
  // After the value's name, without it: "under the worst 1-link attack".
  virtual std::string OutcomeWords() const = 0;
};

}  // namespace gig
