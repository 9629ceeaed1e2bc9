// Describe(FollowerProperties): the line `gig plugins`-style messages give a
// follower. What it acts on is said only when it is not a jammer's links
// valued by the remaining network, so that every existing text stays.
#include <gtest/gtest.h>

#include "gig/attacker.h"
#include "gig/follower.h"

namespace gig {
namespace GIG_TEST_LOCAL {

class Jammer : public Attacker {
 public:
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override { return {}; }
  FollowerResponse BestResponse(const State&) const override { return {}; }
};

TEST(FollowerDescribe, AJammersTextIsAsBefore) {
  EXPECT_EQ(Describe(Jammer().Properties()), "finite actions, zero-sum, exact");
  EXPECT_EQ(Describe(FollowerProperties{}), "own objective, heuristic");  // e.g. a market's follower
}

TEST(FollowerDescribe, SaysWhatAnAttackActsOnAndAnOwnValueRule) {
  FollowerProperties p = Jammer().Properties();
  p.action = {{"robots"}, "remaining-network"};
  EXPECT_EQ(Describe(p), "finite actions, zero-sum, exact, acts on robots");
  p.action = {{"links", "robots"}, "remaining-network"};
  EXPECT_EQ(Describe(p), "finite actions, zero-sum, exact, acts on links and robots");
  p.action = {{"links"}, ""};
  EXPECT_EQ(Describe(p), "finite actions, zero-sum, exact, its own value rule");
  p.action = {{"robots"}, ""};
  EXPECT_EQ(Describe(p), "finite actions, zero-sum, exact, acts on robots, its own value rule");
  p.action = {{"links"}, "expected-remaining"};
  EXPECT_EQ(Describe(p), "finite actions, zero-sum, exact, value rule expected-remaining");
}

}  // namespace
}  // namespace gig
