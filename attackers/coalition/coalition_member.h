// A member of an attack coalition: an attacker made from its own slot
// (`attackers[i]`), with the capabilities the coalition needs of it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/follower.h"
#include "gig/plugin.h"

namespace gig::mas {

struct CoalitionMember {
  std::string plugin;  // the member's plugin name, for details and messages
  std::shared_ptr<Follower> follower;
  FollowerProperties properties;
  const FiniteActionSet* actions = nullptr;
  const ActionEvaluation* evaluation = nullptr;
};

// Validates and makes every member of the list at `key` of ctx.params: at
// least two, each a follower slot validated against its own plugin's schema
// (errors at `key[i]...`), and each an attacker of the network (links and/or
// robots, valued by the network that remains) that lists its actions and
// values a given attack (jamming-exact, jamming-greedy, a robot attacker).
std::vector<CoalitionMember> MakeMembers(const CreateContext& ctx, const std::string& key);

}  // namespace gig::mas
