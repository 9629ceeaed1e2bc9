// Anticipation by reaction (stackelberg's `anticipation: reaction`): for a
// follower with a continuous action set, the leader is handed the follower's
// reaction (gig/reaction.h) instead of an enumerated action set.
#pragma once

#include <memory>
#include <vector>

#include "gig/follower.h"

namespace gig::concepts {

// {the follower's reaction to `state`}. Throws gig::Error when there is no
// follower or the follower has no reaction to anticipate.
std::vector<std::shared_ptr<const Action>> AnticipateReaction(const FollowerNode* follower,
                                                              const State& state);

}  // namespace gig::concepts
