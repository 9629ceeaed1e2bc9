// Markets as games in games (examples/games_in_games/cournot_leader.yaml and
// regulator.yaml): a leader over a Nash game of n Cournot followers, and a
// regulator's tax over that game (three levels), run through the real
// registry, the nash and stackelberg concepts and Ipopt, compared with the
// closed forms of docs/markets.md computed here:
//   q_L = (a − c − t)/(2b),  q_F = (a − c − t)/(2b(n + 1)),
//   t* = −(a − c)/(2n + 1),  Q(t*) = (a − c)/b,  W* = (a − c)²/(2b).
#include <gtest/gtest.h>

#include <string>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

constexpr double kTolerance = 1e-6;
constexpr double kA = 20, kB = 2, kC = 3;  // the examples' demand and cost

double Quantity(const RunReport& r, const std::string& firm) {
  return r.result["steps"].back()["quantities"][firm].get<double>();
}

void ExpectConvergedWithoutFailures(const RunReport& r) {
  EXPECT_EQ(r.result["status"], "converged") << r.result["summary"].dump();
  EXPECT_EQ(r.result["summary"]["solver_failures"], 0);
}

// The example with n followers F1..Fn of cost c: its firms and its
// followers' game replaced whole.
Document LeaderWithFollowers(int n) {
  Document doc = LoadDocumentFile(ExamplePath("games_in_games/cournot_leader.yaml"));
  const std::string cost = std::to_string(kC);
  std::string firms = "[{name: L, cost: " + cost + "}", players = "[";
  for (int i = 1; i <= n; ++i) {
    const std::string name = "F" + std::to_string(i);
    firms += ", {name: " + name + ", cost: " + cost + "}";
    players += (i > 1 ? ", " : "") + std::string("{name: ") + name + ", plugin: market-firm}";
  }
  ApplyOverride(doc, "model.firms=" + firms + "]");
  ApplyOverride(doc, "game.players[0].anticipates.follower.players=" + players + "]");
  return doc;
}

class LeaderOverCournotFollowers : public ::testing::TestWithParam<int> {};

TEST_P(LeaderOverCournotFollowers, MatchesTheClosedForm) {
  const int n = GetParam();
  const RunReport r = RunDocument(BuiltRegistry(), LeaderWithFollowers(n), RunOptions{});
  ExpectConvergedWithoutFailures(r);
  const double leader = (kA - kC) / (2 * kB), follower = (kA - kC) / (2 * kB * (n + 1));
  EXPECT_NEAR(Quantity(r, "L"), leader, kTolerance);
  for (int i = 1; i <= n; ++i)
    EXPECT_NEAR(Quantity(r, "F" + std::to_string(i)), follower, kTolerance) << "F" << i;
  EXPECT_NEAR(r.result["summary"]["price"].get<double>(), kA - kB * (leader + n * follower),
              kTolerance);
  // The leader's recorded value is its profit at the followers' equilibrium,
  // and an untaxed market records no tax.
  const Json& move = r.result["steps"].back()["moves"][0];
  EXPECT_NEAR(move["value"].get<double>(), (kA - kC) * (kA - kC) / (4 * kB * (n + 1)), kTolerance);
  EXPECT_FALSE(r.result["steps"].back().contains("tax"));
}

INSTANTIATE_TEST_SUITE_P(N, LeaderOverCournotFollowers, ::testing::Range(1, 6),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "N" + std::to_string(info.param);
                         });

TEST(RegulatorOverALeader, OptimalTaxMatchesTheClosedForm) {
  const RunReport r = RunExample("games_in_games/regulator.yaml");
  ExpectConvergedWithoutFailures(r);
  const int n = 1;
  const double tax = -(kA - kC) / (2 * n + 1);
  const Json& last = r.result["steps"].back();
  EXPECT_NEAR(last["tax"].get<double>(), tax, kTolerance);
  EXPECT_NEAR(Quantity(r, "L"), (kA - kC - tax) / (2 * kB), kTolerance);
  EXPECT_NEAR(Quantity(r, "F1"), (kA - kC - tax) / (2 * kB * (n + 1)), kTolerance);
  EXPECT_NEAR(last["total_quantity"].get<double>(), (kA - kC) / kB, kTolerance);
  const double welfare = (kA - kC) * (kA - kC) / (2 * kB);
  EXPECT_NEAR(last["welfare"].get<double>(), welfare, kTolerance);
  EXPECT_NEAR(last["moves"][0]["value"].get<double>(), welfare, kTolerance);
}

}  // namespace
}  // namespace gig::testing
