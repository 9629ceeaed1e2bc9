// Attacks that remove robots, recorded and certified by what the attacker
// declares (gig/action_rules.h): run.json's follower_action names the
// removed robots apart from the cut links (format 7), the value recorded is
// the declared rule's (λ₂ of the network that remains, checked here against
// the principal submatrix of the recorded weights' Laplacian), and
// `gig verify` refuses to certify a reply whose value its rule contradicts.
// The attackers are the test plugins of tests/plugins/robot_attackers.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <limits>

#include "gig/certificate.h"
#include "gig/config.h"
#include "gig/result_pair.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

const Registry& WithRobotAttackers() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    r->LoadLibrary(std::string(GIG_TEST_PLUGIN_DIR) + "/libgig-test-robot-attackers.so");
    return r;
  }();
  return *registry;
}

// case 1 for two steps, P1 anticipating `p1_follower`, assessed by
// test-robot-exact and compared with jamming-exact.
Document Case1With(const std::string& p1_follower, bool verify) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  doc.root["game"]["schedule"]["max_steps"] = 2;
  if (!p1_follower.empty()) doc.root["game"]["players"][0]["anticipates"]["follower"] = YAML::Load(p1_follower);
  doc.root["assess"] = YAML::Load("{plugin: test-robot-exact, budget: 1}");
  doc.root["compare"] = YAML::Load("[{name: jammer, plugin: jamming-exact, budget: 1}]");
  doc.root["verify"] = verify;
  return doc;
}

// λ₂ of the recorded network without robot `removed`: the Laplacian of the
// step's weights on the links between the other robots, restricted to them.
double Lambda2Without(const Json& run, const Json& step, const std::string& removed) {
  const Json& robots = run["model"]["robots"];
  const auto n = static_cast<Eigen::Index>(robots.size());
  auto index = [&](const Json& id) {
    for (Eigen::Index r = 0; r < n; ++r)
      if (robots[static_cast<std::size_t>(r)] == id) return r;
    return Eigen::Index{-1};
  };
  Eigen::MatrixXd lap = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < run["model"]["links"].size(); ++k) {
    const Json& ends = run["model"]["links"][k]["robots"];
    if (ends[0] == removed || ends[1] == removed) continue;
    const Eigen::Index i = index(ends[0]), j = index(ends[1]);
    const double w = step["weights"][k].get<double>();
    lap(i, j) -= w, lap(j, i) -= w, lap(i, i) += w, lap(j, j) += w;
  }
  std::vector<Eigen::Index> keep;
  for (Eigen::Index r = 0; r < n; ++r)
    if (robots[static_cast<std::size_t>(r)] != removed) keep.push_back(r);
  Eigen::MatrixXd sub(keep.size(), keep.size());
  for (std::size_t p = 0; p < keep.size(); ++p)
    for (std::size_t q = 0; q < keep.size(); ++q) sub(p, q) = lap(keep[p], keep[q]);
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sub).eigenvalues()(1);
}

TEST(RobotAttackRecord, FollowerActionNamesTheRemovedRobotsAndItsValueIsTheRemainingNetworks) {
  RunOptions options;
  const Json run = RunDocument(WithRobotAttackers(), Case1With("", false), options).result;
  EXPECT_EQ(run["format_version"], kRunFormatVersion);
  EXPECT_EQ(kRunFormatVersion, 7);
  for (const Json& step : run["steps"]) {
    const Json& action = step["follower_action"];
    ASSERT_TRUE(action.is_object()) << action.dump();
    EXPECT_EQ(action["links"], Json::array());
    ASSERT_EQ(action["robots"].size(), 1u);
    // The least λ₂ over every single robot removed, by brute force.
    double least = std::numeric_limits<double>::infinity();
    for (const Json& robot : run["model"]["robots"])
      least = std::min(least, Lambda2Without(run, step, robot.get<std::string>()));
    EXPECT_NEAR(step["follower_value"].get<double>(), least, 1e-9);
    EXPECT_NEAR(step["follower_value"].get<double>(),
                Lambda2Without(run, step, action["robots"][0].get<std::string>()), 1e-9);
    EXPECT_GT(step["follower_value"].get<double>(), 1e-3);  // not an isolated vertex's 0
    // A link cut keeps its record: the list of its links.
    const Json& jammer = step["compared"]["jammer"]["action"];
    ASSERT_TRUE(jammer.is_array());
    ASSERT_EQ(jammer.size(), 1u);
    EXPECT_TRUE(jammer[0].is_array() && jammer[0].size() == 2u) << jammer.dump();
  }
  EXPECT_EQ(run["summary"]["follower_action"], run["steps"].back()["follower_action"]);
}

// An operator anticipating an attacker that reports λ₂ with the removed robot
// left as an isolated vertex (0) is never certified against that value.
TEST(RobotAttackRecord, VerifyRefusesAReplyWhoseValueItsDeclaredRuleContradicts) {
  RunOptions options;
  const Json run =
      RunDocument(WithRobotAttackers(),
                  Case1With("{plugin: test-isolating-robot-attacker, budget: 1}", true), options)
          .result;
  const Json& certificate = run["certificate"];
  EXPECT_FALSE(certificate["certified"].get<bool>());
  const Json& p1 = certificate["players"][0];
  EXPECT_EQ(p1["name"], "P1");
  EXPECT_FALSE(p1["certified"].get<bool>());
  EXPECT_THAT(p1["reason"].get<std::string>(), HasSubstr("but the rule it declares (remaining-network) gives"));
  ASSERT_TRUE(p1.contains("follower")) << p1.dump();
  const Json& follower = p1["follower"];
  EXPECT_NEAR(follower["value_reported"].get<double>(), 0.0, 1e-12);  // an isolated vertex's λ₂
  EXPECT_EQ(follower["value_rule"], "remaining-network");
  EXPECT_GT(follower["value"].get<double>(), 1e-3);
  EXPECT_TRUE(follower["action"].is_object()) << follower["action"].dump();
}

// The same operator anticipating the correct robot attacker: its replies
// agree with their rule, so nothing of that is said.
TEST(RobotAttackRecord, VerifyAcceptsAReplyValuedByItsDeclaredRule) {
  RunOptions options;
  const Json run = RunDocument(WithRobotAttackers(),
                               Case1With("{plugin: test-robot-exact, budget: 1}", true), options)
                       .result;
  const Json& p1 = run["certificate"]["players"][0];
  EXPECT_THAT(p1.value("reason", ""), ::testing::Not(HasSubstr("the rule it declares")));
  EXPECT_THAT(p1.value("reason", ""), ::testing::Not(HasSubstr("does not anticipate the follower")));
  ASSERT_TRUE(p1.contains("follower")) << p1.dump();
  EXPECT_FALSE(p1["follower"].contains("value_reported"));
  EXPECT_TRUE(p1["follower"]["exact"].get<bool>());
}

// A program that values the follower's actions otherwise than the follower
// (every removal at 0, an isolated vertex's λ₂) bounds nothing: its
// optimum is far below the follower's value of its own reply.
TEST(RobotAttackRecord, VerifyRefusesAProgramThatValuesTheFollowerOtherwise) {
  Document doc = Case1With("", true);
  doc.root["game"]["players"][0] = YAML::Load(
      "{name: P1, plugin: test-isolating-operator, period: 2, anticipates: {concept: stackelberg, "
      "follower: {plugin: test-robot-exact, budget: 1}}}");
  RunOptions options;
  const Json run = RunDocument(WithRobotAttackers(), doc, options).result;
  const Json& p1 = run["certificate"]["players"][0];
  EXPECT_EQ(p1["name"], "P1");
  EXPECT_FALSE(p1["certified"].get<bool>());
  EXPECT_THAT(p1.value("reason", ""),
              HasSubstr("the program does not anticipate the follower's actions as the follower values them"));
  // The follower's value is the remaining network's, not 0.
  EXPECT_GT(p1["value_best"].get<double>(), 1e-3);
}

// A follower whose value rule is its own is never revalued: its 0.125 stands
// (the certificate says nothing of a rule), and it is exact as it declares.
TEST(RobotAttackRecord, VerifyNeverRevaluesAFollowersOwnRule) {
  Document doc = Case1With("", true);
  doc.root["game"]["players"][0] = YAML::Load(
      "{name: P1, plugin: test-isolating-operator, period: 2, anticipates: {concept: stackelberg, "
      "follower: {plugin: test-own-rule-robot-attacker, budget: 1}}}");
  RunOptions options;
  const Json run = RunDocument(WithRobotAttackers(), doc, options).result;
  const Json& p1 = run["certificate"]["players"][0];
  EXPECT_THAT(p1.value("reason", ""), ::testing::Not(HasSubstr("the rule it declares")));
  ASSERT_TRUE(p1.contains("follower")) << p1.dump();
  EXPECT_EQ(p1["follower"]["value"], 0.125);
  EXPECT_FALSE(p1["follower"].contains("value_reported"));
  EXPECT_EQ(p1["value_now"], 0.125);
}

}  // namespace
}  // namespace gig::testing
