// Player nodes over objects a test owns (not deleted by the node), composed
// as the engine composes them: capabilities queried, properties checked.
#pragma once

#include <memory>

#include "gig/concept.h"

namespace gig::testing {

inline PlayerNode Lead(Player& player, Follower* follower = nullptr) {
  PlayerNode node = ComposePlayer("leader", 1, std::shared_ptr<Player>(&player, [](Player*) {}));
  if (follower)
    node.follower =
        ComposeFollower(std::shared_ptr<Follower>(follower, [](Follower*) {}), "test-follower");
  return node;
}

}  // namespace gig::testing
