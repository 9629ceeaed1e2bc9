#include "stackelberg/stackelberg.h"

namespace gig::concepts {

Response Stackelberg::Respond(Player& leader, const Attacker* follower, const State& state,
                              Solver& solver) {
  std::vector<std::shared_ptr<const Action>> anticipated;
  if (follower) anticipated = follower->Actions(state);
  Response r = leader.BestResponse(state, anticipated, solver);
  r.details["anticipated_actions"] = anticipated.size();
  return r;
}

Schema Stackelberg::ParamSchema() {
  Schema s;
  s.Enum("anticipation", {"enumerate"},
         "how the follower's actions are anticipated: enumerate = all of them")
      .Default("enumerate");
  return s;
}

}  // namespace gig::concepts
