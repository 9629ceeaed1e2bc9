// The check of every point shared by K ranks (sweep_check_share.h) gives
// what the one-process check gives: the same verdicts in point order, and
// for bad points the error of the lowest bad index, word for word.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sweep_check_share.h"
#include "sweep_file.h"
#include "sweep_plan.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using sweep::CheckedPoint;
using sweep::CheckShare;

const Registry& Plugins() {
  static Registry* registry = [] {
    ::setenv("GIG_PLUGIN_PATH", GIG_TEST_PLUGIN_DIR, 1);  // the test generator
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

// Each rank's share as it travels (text and back), merged.
std::vector<CheckedPoint> Shared(const sweep::SweepPlan& plan, const sweep::PointMaker& maker, int ranks) {
  std::vector<CheckShare> shares;
  for (int r = 0; r < ranks; ++r)
    shares.push_back(sweep::ShareFromText(sweep::ShareText(sweep::CheckShareOf(plan, maker, Plugins(), r, ranks))));
  return sweep::MergeShares(std::move(shares), plan.points.size());
}

std::string ErrorText(const std::function<void()>& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    return std::string("config: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("other: ") + e.what();
  }
  return "no error";
}

TEST(SweepCheckShare, KRanksGiveTheOneProcessVerdictsInPointOrder) {
  const std::string dir = TempDir("share");
  const auto plan = sweep::MakePlan(sweep::LoadSweepFile(GeneratorSweep(dir, 5)));  // 10 points
  const sweep::PointMaker maker(plan, Plugins());
  const std::vector<CheckedPoint> one = sweep::CheckPoints(plan, maker, Plugins());
  ASSERT_EQ(one.size(), 10u);
  for (int ranks : {1, 2, 3, 4, 16}) {
    const std::vector<CheckedPoint> shared = Shared(plan, maker, ranks);
    ASSERT_EQ(shared.size(), one.size()) << ranks;
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(shared[i].config_hash, one[i].config_hash) << ranks << " " << i;
      EXPECT_EQ(shared[i].config.dump(), one[i].config.dump()) << ranks << " " << i;
      EXPECT_EQ(shared[i].plugins.dump(), one[i].plugins.dump()) << ranks << " " << i;
      EXPECT_EQ(shared[i].warnings, one[i].warnings) << ranks << " " << i;
      EXPECT_EQ(shared[i].follower_words, one[i].follower_words) << ranks << " " << i;
    }
  }
}

TEST(SweepCheckShare, TheErrorIsThatOfTheLowestBadPointWhicheverRankFoundIt) {
  const std::string dir = TempDir("share-bad");
  // Points 2 and 4 are bad, for different reasons.
  WriteText(dir + "/s.yaml", "config: " + ExamplePath("paper/case1.yaml") +
                                 "\nset:\n  game.schedule.max_steps: [5, 6, 0, 7, -3, 8]\n");
  const auto plan = sweep::MakePlan(sweep::LoadSweepFile(dir + "/s.yaml"));
  const sweep::PointMaker maker(plan, Plugins());
  const std::string one = ErrorText([&] { sweep::CheckPoints(plan, maker, Plugins()); });
  ASSERT_NE(one.find("config: "), std::string::npos) << one;
  ASSERT_NE(one.find("max_steps[2]"), std::string::npos) << one;
  // With 3 ranks point 2 is rank 2's first and point 4 rank 1's second.
  for (int ranks : {1, 2, 3, 4}) EXPECT_EQ(ErrorText([&] { Shared(plan, maker, ranks); }), one) << ranks;
}

TEST(SweepCheckShare, ARankThatCouldNotReadTheSweepFailsTheMerge) {
  const std::string dir = TempDir("share-unread");
  const auto plan = sweep::MakePlan(sweep::LoadSweepFile(GeneratorSweep(dir, 2)));
  const sweep::PointMaker maker(plan, Plugins());
  std::vector<CheckShare> shares{sweep::CheckShareOf(plan, maker, Plugins(), 0, 2),
                                 sweep::ShareFromText(sweep::ShareText(sweep::FailedShare(1, "rank 1 could not read")))};
  EXPECT_EQ(ErrorText([&] { sweep::MergeShares(std::move(shares), plan.points.size()); }), "other: rank 1 could not read");
  // Shares that leave a point out, or a message that is not a share, are errors too.
  std::vector<CheckShare> half{sweep::CheckShareOf(plan, maker, Plugins(), 0, 2)};
  EXPECT_NE(ErrorText([&] { sweep::MergeShares(std::move(half), plan.points.size()); }).find("checked by no rank"),
            std::string::npos);
  EXPECT_NE(ErrorText([&] { sweep::ShareFromText("{\"points\": 3}"); }).find("unreadable"), std::string::npos);
}

}  // namespace
}  // namespace gig::testing
