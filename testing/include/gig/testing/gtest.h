// The family-neutral conformance kits as GoogleTest tests: one line per plugin.
//
//   #include "gig/testing/gtest.h"
//   GIG_FOLLOWER_CONFORMANCE(MarketFollower, gig::testing::MarketsFixture(), "market-follower",
//                            "{firm: F2}");
//   GIG_SOLVER_CONFORMANCE(Csdp, "csdp", "{}");
//
// The MAS game's kits (attackers, players, concepts on MAS instances) are in
// mas_gtest.h. The first argument names the test (FollowerConformance.X, ...);
// the optional last one is the kit's options (designated initializers).
// Plugins are found on the default search path (the built-in plugins beside
// libgig.so, then GIG_PLUGIN_PATH). Link gig::testing and GTest::gtest_main.
#pragma once

#include <gtest/gtest.h>

#include "gig/testing/follower_kit.h"
#include "gig/testing/solver_kit.h"

namespace gig::testing::detail {
inline SolverKitOptions SolverOptions(SolverKitOptions options = {}) { return options; }
inline FollowerKitOptions FollowerOptions(FollowerKitOptions options = {}) { return options; }
inline void Report(const Failures& failures) {
  for (const std::string& failure : failures) ADD_FAILURE() << failure;
}
}  // namespace gig::testing::detail

#define GIG_SOLVER_CONFORMANCE(test, plugin, params, ...)                        \
  TEST(SolverConformance, test) {                                                \
    ::gig::testing::detail::Report(::gig::testing::CheckSolver(                  \
        plugin, params, ::gig::testing::detail::SolverOptions(__VA_ARGS__)));    \
  }
// `fixture` is a GameFixture of the follower's family (MasFixture(), ...).
#define GIG_FOLLOWER_CONFORMANCE(test, fixture, plugin, params, ...)             \
  TEST(FollowerConformance, test) {                                              \
    ::gig::testing::detail::Report(::gig::testing::CheckFollower(                \
        fixture, plugin, params, ::gig::testing::detail::FollowerOptions(__VA_ARGS__))); \
  }
