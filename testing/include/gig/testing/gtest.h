// The conformance kits as GoogleTest tests: one line per plugin.
//
//   #include "gig/testing/gtest.h"
//   GIG_ATTACKER_CONFORMANCE(JammingExact, "jamming-exact", "{budget: 2}");
//   GIG_ATTACKER_CONFORMANCE(RandomJammer, "random-jammer", "{budget: 2, seed: 7}",
//                            {.claims_best_response = false});
//   GIG_PLAYER_CONFORMANCE(MasOperator, "mas-operator", "{controls: [ugv]}");
//   GIG_SOLVER_CONFORMANCE(Csdp, "csdp", "{}");
//   GIG_CONCEPT_CONFORMANCE(Nash, "nash", "{schedule: {max_steps: 4}}");
//
// The first argument names the test (AttackerConformance.JammingExact, ...);
// the optional last one is the kit's options (designated initializers).
// Plugins are found on the default search path (the built-in plugins beside
// libgig.so, then GIG_PLUGIN_PATH). Link gig::testing and GTest::gtest_main.
#pragma once

#include <gtest/gtest.h>

#include "gig/testing/attacker_kit.h"
#include "gig/testing/concept_kit.h"
#include "gig/testing/player_kit.h"
#include "gig/testing/solver_kit.h"

namespace gig::testing::detail {
inline AttackerKitOptions AttackerOptions(AttackerKitOptions options = {}) { return options; }
inline PlayerKitOptions PlayerOptions(PlayerKitOptions options = {}) { return options; }
inline SolverKitOptions SolverOptions(SolverKitOptions options = {}) { return options; }
inline ConceptKitOptions ConceptOptions(ConceptKitOptions options = {}) { return options; }
inline void Report(const Failures& failures) {
  for (const std::string& failure : failures) ADD_FAILURE() << failure;
}
}  // namespace gig::testing::detail

#define GIG_ATTACKER_CONFORMANCE(test, plugin, params, ...)                      \
  TEST(AttackerConformance, test) {                                              \
    ::gig::testing::detail::Report(::gig::testing::CheckAttacker(                \
        plugin, params, ::gig::testing::detail::AttackerOptions(__VA_ARGS__)));  \
  }
#define GIG_PLAYER_CONFORMANCE(test, plugin, params, ...)                        \
  TEST(PlayerConformance, test) {                                                \
    ::gig::testing::detail::Report(::gig::testing::CheckPlayer(                  \
        plugin, params, ::gig::testing::detail::PlayerOptions(__VA_ARGS__)));    \
  }
#define GIG_SOLVER_CONFORMANCE(test, plugin, params, ...)                        \
  TEST(SolverConformance, test) {                                                \
    ::gig::testing::detail::Report(::gig::testing::CheckSolver(                  \
        plugin, params, ::gig::testing::detail::SolverOptions(__VA_ARGS__)));    \
  }
#define GIG_CONCEPT_CONFORMANCE(test, plugin, params, ...)                       \
  TEST(ConceptConformance, test) {                                               \
    ::gig::testing::detail::Report(::gig::testing::CheckConcept(                 \
        plugin, params, ::gig::testing::detail::ConceptOptions(__VA_ARGS__)));   \
  }
