// The family-neutral player and concept kits (player_kit.h, concept_kit.h)
// catch what they promise to, on a family other than the MAS game: each
// misbehaving test plugin (tests/plugins/misbehaving_finite.cpp) fails with
// the rule it breaks named, and the finite family's own plugins pass.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "gig/testing/concept_kit.h"
#include "gig/testing/finite_fixture.h"
#include "gig/testing/player_kit.h"
#include "test_plugins.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

// Every failure of `f` names `rule`, and there is one per instance at least.
void ExpectEachInstanceFails(const Failures& f, int instances, const std::string& rule) {
  EXPECT_GE(f.size(), static_cast<std::size_t>(instances)) << All(f);
  for (const std::string& failure : f) EXPECT_THAT(failure, HasSubstr(rule)) << failure;
}

TEST(NeutralConformanceKits, PlayerGivingTwoResponsesToOneStateFails) {
  const PlayerKitOptions options{.instances = 2, .registry = &BuiltAndTestPlugins()};
  ExpectEachInstanceFails(CheckPlayerOn(FiniteFixture(), "test-restless-player", "{}", options),
                          options.instances, "two responses to the same state differ");
}

TEST(NeutralConformanceKits, PlayerWithAUsableSolveAndANonFiniteValueFails) {
  const PlayerKitOptions options{.instances = 2, .registry = &BuiltAndTestPlugins()};
  ExpectEachInstanceFails(CheckPlayerOn(FiniteFixture(), "test-nan-player", "{}", options),
                          options.instances, "a usable solve with a value that is not finite");
}

TEST(NeutralConformanceKits, PlayerChangingAPartItDoesNotControlFails) {
  const PlayerKitOptions options{.instances = 2, .registry = &BuiltAndTestPlugins()};
  ExpectEachInstanceFails(
      CheckPlayerOn(FiniteFixture(), "test-meddling-player", "{player: row}", options),
      options.instances, "its move changes col, which it does not control (it controls: row)");
}

// The same rules with a follower anticipated: both checks of each instance fail.
TEST(NeutralConformanceKits, PlayerIsCheckedAnticipatingItsFollowerToo) {
  const PlayerKitOptions options{.instances = 1,
                                 .follower = "finite-follower",
                                 .follower_params = "{player: col}",
                                 .registry = &BuiltAndTestPlugins()};
  const Failures f = CheckPlayerOn(FiniteFixture(), "test-nan-player", "{}", options);
  ASSERT_EQ(f.size(), 2u) << All(f);
  EXPECT_THAT(f[0], HasSubstr("(no anticipation)"));
  EXPECT_THAT(f[1], HasSubstr("(anticipating finite-follower)"));
}

TEST(NeutralConformanceKits, DynamicsRunningDifferentlyFromTheSameConfigFails) {
  const ConceptKitOptions options{.instances = 1,
                                  .players = {{.name = "row", .plugin = "finite-player"},
                                              {.name = "col", .plugin = "finite-player"}},
                                  .registry = &BuiltAndTestPlugins()};
  const Failures f = CheckConceptOn(FiniteFixture(), "test-restless-dynamics", "{}", options);
  ASSERT_EQ(f.size(), 1u) << All(f);
  EXPECT_THAT(f[0], HasSubstr("run again from the same config, it reported"));
}

// The conforming plugins of the same family pass the same checks.
TEST(NeutralConformanceKits, TheFinitePlayerPassesWhereTheMisbehavingOnesFail) {
  const Failures f = CheckPlayerOn(FiniteFixture(), "finite-player", "{player: row}",
                                   {.instances = 2, .registry = &BuiltAndTestPlugins()});
  EXPECT_TRUE(f.empty()) << All(f);
}

}  // namespace
}  // namespace gig::testing
