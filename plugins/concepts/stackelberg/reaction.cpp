#include "stackelberg/reaction.h"

#include <typeinfo>

#include "gig/error.h"

namespace gig::concepts {

std::vector<std::shared_ptr<const Action>> AnticipateReaction(const FollowerNode* follower,
                                                              const State& state) {
  if (follower == nullptr)
    throw Error("stackelberg (anticipation: reaction): the leader has no follower to anticipate");
  const ReactionFunction* reactive = follower->reaction;
  if (reactive == nullptr)
    throw Error(
        "stackelberg (anticipation: reaction): the follower has a finite action set and no "
        "reaction; use anticipation: enumerate");
  std::shared_ptr<const Action> reaction = reactive->Reaction(state);
  if (!reaction) throw Error("stackelberg (anticipation: reaction): the follower gave no reaction");
  return {std::move(reaction)};
}

}  // namespace gig::concepts
