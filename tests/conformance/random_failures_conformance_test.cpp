// random-failures against the family-neutral follower kit (gig/testing/
// follower_kit.h): its declaration agrees with what it implements (no action
// set: it is nature, not an adversary), and its replies are deterministic
// and finite, enumerated and by Monte Carlo (the same seed, the same draws).
#include "gig/testing/mas_gtest.h"

GIG_FOLLOWER_CONFORMANCE(RandomFailuresLinks, ::gig::testing::MasFixture(), "random-failures",
                         "{p: 0.2, targets: cross-layer}")
GIG_FOLLOWER_CONFORMANCE(RandomFailuresRobotsQuantile, ::gig::testing::MasFixture(),
                         "random-failures", "{p: 0.3, of: robots, measure: quantile, alpha: 0.1}")
GIG_FOLLOWER_CONFORMANCE(RandomFailuresMonteCarloCvar, ::gig::testing::MasFixture(),
                         "random-failures",
                         "{p: 0.2, exact_up_to: 0, samples: 200, measure: cvar, alpha: 0.2}")
