// A player's capability checked at composition against the follower it
// anticipates (in its own header: only composition and the players that
// offer it include it).
#pragma once

#include <optional>
#include <string>

#include "gig/follower.h"

namespace gig {

// Capability: which followers this player's program can anticipate, by what
// they declare (FollowerProperties, e.g. its ActionDeclaration). Asked at
// composition for the follower it anticipates; a refusal is a config error at
// the follower's plugin key, so that a follower whose actions or value the
// program would misread never runs (the MAS operator: links and robots,
// valued by the remaining network).
class GIG_API FollowerCheck {
 public:
  virtual ~FollowerCheck();
  // Empty when it can anticipate a follower declaring `follower`; else why
  // not, as a sentence saying what it can anticipate.
  virtual std::optional<std::string> CannotAnticipate(const FollowerProperties& follower) const = 0;
};

}  // namespace gig
