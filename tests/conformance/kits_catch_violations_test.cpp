// The conformance kits catch what they promise to: each misbehaving test
// plugin (tests/plugins/misbehaving.cpp, the echo solver of good.cpp) fails
// with the rule it breaks named, and conforming plugins pass.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "gig/testing/attacker_kit.h"
#include "gig/testing/follower_kit.h"
#include "gig/testing/mas_concept_kit.h"
#include "gig/testing/mas_fixture.h"
#include "gig/testing/mas_player_kit.h"
#include "gig/testing/solver_kit.h"
#include "test_plugins.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

TEST(ConformanceKits, AttackerCuttingAProtectedLinkFails) {
  AttackerKitOptions options{.registry = &BuiltAndTestPlugins()};
  const Failures f = CheckAttacker("test-protected-cutter", "{budget: 2}", options);
  ASSERT_EQ(f.size(), static_cast<std::size_t>(options.instances)) << All(f);
  EXPECT_THAT(f[0], HasSubstr("cuts protected link"));
}

TEST(ConformanceKits, AttackerUnderItsBudgetFails) {
  const Failures f = CheckAttacker("test-short-cutter", "{budget: 2}",
                                   {.registry = &BuiltAndTestPlugins()});
  ASSERT_FALSE(f.empty());
  EXPECT_THAT(f[0], HasSubstr("it cuts 1 links, the budget is 2"));
}

TEST(ConformanceKits, AttackerWorseThanGreedyFailsOnlyWhenItClaimsBestResponse) {
  const Failures claimed = CheckAttacker("test-last-cutter", "{budget: 2}",
                                         {.instances = 6, .registry = &BuiltAndTestPlugins()});
  ASSERT_FALSE(claimed.empty());
  for (const std::string& failure : claimed) EXPECT_THAT(failure, HasSubstr("greedy")) << failure;
  EXPECT_TRUE(CheckAttacker("test-last-cutter", "{budget: 2}",
                            {.instances = 6, .claims_best_response = false,
                             .registry = &BuiltAndTestPlugins()})
                  .empty());
}

// An attacker that judges positions instead of the state's network passes
// on a fresh state but not on a leader's anticipated one (its own weights, a
// link jammed): what an attacker written from the positions gets wrong.
TEST(ConformanceKits, AttackerJudgingPositionsInsteadOfTheStateFails) {
  const Failures f = CheckAttacker("test-positions-cutter", "{budget: 2}",
                                   {.claims_best_response = false,
                                    .registry = &BuiltAndTestPlugins()});
  ASSERT_FALSE(f.empty());
  for (const std::string& failure : f)
    EXPECT_THAT(failure, HasSubstr("judge the state's network, not its positions")) << failure;
}

// An attacker whose budget is not a number of links: its rule replaces the
// kit's "exactly `budget` links", and the kit needs no `budget` then.
TEST(ConformanceKits, AttackerActionRuleReplacesTheLinkBudget) {
  const auto exactly = [](std::size_t size) {
    return [size](const mas::Model&, const mas::LinkCut& cut) -> std::string {
      return cut.links().size() == size ? "" : "not " + std::to_string(size) + " links";
    };
  };
  const AttackerKitOptions pass{.claims_best_response = false,
                                .registry = &BuiltAndTestPlugins(),
                                .action_rule = exactly(1)};
  EXPECT_TRUE(CheckAttacker("test-short-cutter", "{budget: 2}", pass).empty())
      << All(CheckAttacker("test-short-cutter", "{budget: 2}", pass));
  const AttackerKitOptions fail{.claims_best_response = false,
                                .registry = &BuiltAndTestPlugins(),
                                .action_rule = exactly(2)};
  const Failures f = CheckAttacker("test-short-cutter", "{budget: 2}", fail);
  ASSERT_FALSE(f.empty());
  EXPECT_THAT(f[0], HasSubstr("not 2 links"));
}

// Robot attackers (tests/plugins/robot_attackers.cpp): the kit holds each to
// the items and the value rule it declares, computed from the state.
Failures CheckRobotAttacker(const std::string& name, const std::string& params,
                            AttackerKitOptions options = {}) {
  options.registry = &BuiltAndTestPlugins();
  return CheckAttacker(name, params, options);
}

// On every instance (the kit's 4), a failure says `what`.
void ExpectEveryFailureSays(const Failures& f, const std::string& what) {
  ASSERT_FALSE(f.empty()) << "the kit accepted it";
  for (int instance = 1; instance <= AttackerKitOptions{}.instances; ++instance) {
    const std::string on = "random instance " + std::to_string(instance) + ": ";
    EXPECT_TRUE(std::any_of(f.begin(), f.end(), [&](const std::string& failure) {
      return failure.find(on) != std::string::npos && failure.find(what) != std::string::npos;
    })) << "no failure on instance " << instance << " says \"" << what << "\": " << All(f);
  }
}

TEST(ConformanceKits, RobotAttackerDeclaringItsRuleAndKeepingItPasses) {
  for (const char* params : {"{budget: 1}", "{budget: 2}", "{budget: 2, protected_robots: [uav.1, ugv.2]}"})
    EXPECT_TRUE(CheckRobotAttacker("test-robot-exact", params).empty())
        << params << ": " << All(CheckRobotAttacker("test-robot-exact", params));
}

// The two wrong node attackers of a new user: one that reports 0 for every
// robot (and so takes the first), one that values a removal as λ₂ with the
// robot still there, its links cut (an isolated vertex, λ₂ = 0).
TEST(ConformanceKits, RobotAttackerReportingZeroForEveryRobotFails) {
  ExpectEveryFailureSays(CheckRobotAttacker("test-zero-robot-attacker", "{budget: 1}"),
                         "its declared rule (remaining-network) gives");
}

TEST(ConformanceKits, RobotAttackerValuingAnIsolatedVertexFails) {
  ExpectEveryFailureSays(CheckRobotAttacker("test-isolating-robot-attacker", "{budget: 1}"),
                         "removed robots gone, not isolated vertices");
}

TEST(ConformanceKits, AttackerWhoseActionsAreNotWhatItDeclaresFails) {
  // Declares robots, cuts a robot's links instead (a LinkCut).
  ExpectEveryFailureSays(CheckRobotAttacker("test-links-for-robot-attacker", "{budget: 1}"),
                         "it cuts links, but declares that its actions are robots only");
  // Declares links (the jammer's default), removes robots.
  ExpectEveryFailureSays(CheckRobotAttacker("test-undeclared-robot-attacker", "{budget: 1}"),
                         "it removes robots, but declares that its actions are links only");
}

TEST(ConformanceKits, RobotAttackerRemovingAProtectedRobotFails) {
  ExpectEveryFailureSays(
      CheckRobotAttacker("test-unprotecting-robot-attacker", "{budget: 1, protected_robots: [uav]}",
                         {.claims_best_response = false}),
      "one of its protected_robots");
}

// Its own rule (""): the kit checks its items, not its value (0.125 for
// every removal), and compares nothing with greedy.
TEST(ConformanceKits, RobotAttackerWithItsOwnRuleIsNotRevalued) {
  EXPECT_TRUE(CheckRobotAttacker("test-own-rule-robot-attacker", "{budget: 1}").empty())
      << All(CheckRobotAttacker("test-own-rule-robot-attacker", "{budget: 1}"));
}

// Greedy over robots: removing, one at a time, the robot whose loss lowers
// λ₂ most. An attacker keeping the least harmful removal is worse than that.
TEST(ConformanceKits, RobotAttackerWorseThanGreedyOverRobotsFailsOnlyWhenItClaimsBestResponse) {
  const Failures claimed = CheckRobotAttacker("test-poor-robot-attacker", "{budget: 2}");
  ExpectEveryFailureSays(claimed, "greedy over the same robots leaves");
  EXPECT_TRUE(CheckRobotAttacker("test-poor-robot-attacker", "{budget: 2}",
                                 {.claims_best_response = false})
                  .empty());
}

// A rule given the state: what the attack removes, judged in the state it
// answers; a rule written for link cuts refuses an attack on robots.
TEST(ConformanceKits, ActionRuleSeesTheStateAndTheRobots) {
  const AttackerKitOptions two{
      .action_rule = [](const mas::Model&, const mas::MasState& state,
                        const mas::NetworkAttack& attack) -> std::string {
        for (int r : attack.robots())
          if (state.failed().count(r)) return "it removes a robot already lost";
        return attack.robots().size() == 2 ? "" : "not 2 robots";
      }};
  EXPECT_TRUE(CheckRobotAttacker("test-robot-exact", "{budget: 2}", two).empty())
      << All(CheckRobotAttacker("test-robot-exact", "{budget: 2}", two));
  const AttackerKitOptions links_only{
      .claims_best_response = false,
      .action_rule = [](const mas::Model&, const mas::LinkCut&) -> std::string { return ""; }};
  ExpectEveryFailureSays(CheckRobotAttacker("test-robot-exact", "{budget: 1}", links_only),
                         "its action rule judges link cuts only");
}

TEST(ConformanceKits, FollowerDeclaringACapabilityItLacksFails) {
  const Failures f = CheckFollower(MasFixture(), "test-lying-follower", "{}",
                                   {.instances = 1, .registry = &BuiltAndTestPlugins()});
  ASSERT_EQ(f.size(), 1u) << All(f);
  EXPECT_THAT(f[0], HasSubstr("declares reaction = true but does not implement gig::ReactionFunction"));
}

TEST(ConformanceKits, FollowerClaimingAnExactZeroSumReplyThatIsNotTheMinimumFails) {
  const Failures f = CheckFollower(MasFixture(), "test-not-minimal-cutter", "{}",
                                   {.instances = 6, .registry = &BuiltAndTestPlugins()});
  ASSERT_FALSE(f.empty());
  for (const std::string& failure : f)
    EXPECT_THAT(failure, HasSubstr("declares an exact zero-sum reply")) << failure;
}

TEST(ConformanceKits, PlayerMovingOthersUpAndTooFarFails) {
  const Failures f = CheckPlayer("test-wanderer", "{controls: [ugv], max_move: 0.2}",
                                 {.instances = 1, .registry = &BuiltAndTestPlugins()});
  const std::string all = All(f);
  EXPECT_THAT(all, HasSubstr("which it does not control"));
  EXPECT_THAT(all, HasSubstr("changed altitude"));
  EXPECT_THAT(all, HasSubstr("> max_move"));
}

TEST(ConformanceKits, SolverIgnoringTheConstraintsFails) {
  const Failures f = CheckSolver("test-echo-solver", "{scale: 3.0}",
                                 {.instances = 1, .registry = &BuiltAndTestPlugins()});
  const std::string all = All(f);
  EXPECT_THAT(all, HasSubstr("violates a constraint"));
  EXPECT_THAT(all, HasSubstr("the optimum is"));
  EXPECT_THAT(all, HasSubstr("on an infeasible program: reported optimal"));
}

TEST(ConformanceKits, DynamicsSkippingAStepAndMovingUnreportedFails) {
  const Failures f = CheckConcept("test-leaky-dynamics", "{}",
                                  {.instances = 1, .registry = &BuiltAndTestPlugins()});
  const std::string all = All(f);
  EXPECT_THAT(all, HasSubstr("it returned 3 steps and reported 2"));
  EXPECT_THAT(all, HasSubstr("step 2: expected step 1"));
  EXPECT_THAT(all, HasSubstr("the state is not the previous one changed by the reported moves"));
  EXPECT_THAT(all, HasSubstr("step 3: Pugv moved, its period is 2")) << all;
}

}  // namespace
}  // namespace gig::testing
