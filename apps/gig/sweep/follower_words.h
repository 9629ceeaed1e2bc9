// What a point's follower_value is, in the assessed follower's words, after
// the game's value: "under the worst 1-link attack" (sweep.json
// `follower_words`, the sweep figures' y labels). The follower's own words
// when it offers them (gig/follower_words.h), else words made from what it
// declares and its config:
//   links, budget ψ       "under the worst ψ-link attack" (exact), "under the
//                         ψ-link attack of PLUGIN" (a heuristic); targets
//                         cross-layer / in-layer named: "worst 1-link cross-layer attack"
//   robots, budget ψ      "after the worst loss of ψ robot(s)" (or "of PLUGIN")
//   links and robots      "under the worst attack of cost at most B"
// and "" when neither applies (the game's own words are used then).
#pragma once

#include <string>

#include "gig/engine.h"

namespace gig::sweep {

std::string FollowerWords(const Composition& composition);

}  // namespace gig::sweep
