// The example plugins against gig's conformance kits. The random jammer does
// not claim a best response, so it is not compared with greedy.
#include "gig/testing/mas_gtest.h"

GIG_ATTACKER_CONFORMANCE(RandomJammer, "random-jammer", "{budget: 2, seed: 7}",
                         {.claims_best_response = false})
GIG_PLAYER_CONFORMANCE(Huddle, "huddle", "{controls: [ugv], max_move: 0.3}")
