#include "stackelberg/stackelberg.h"

#include "stackelberg/reaction.h"

namespace gig::concepts {

Response Stackelberg::Respond(Player& leader, const Attacker* follower, const State& state,
                              Solver& solver) {
  std::vector<std::shared_ptr<const Action>> anticipated;
  if (anticipation_ == "reaction") anticipated = AnticipateReaction(follower, state);
  else if (follower) anticipated = follower->Actions(state);
  Response r = leader.BestResponse(state, anticipated, solver);
  r.details["anticipated_actions"] = anticipated.size();
  return r;
}

Schema Stackelberg::ParamSchema() {
  Schema s;
  s.Enum("anticipation", {"enumerate", "reaction"},
         "how the follower's actions are anticipated: enumerate = all of them; reaction = "
         "its best response as a function of the leader's (continuous followers)")
      .Default("enumerate");
  return s;
}

}  // namespace gig::concepts
