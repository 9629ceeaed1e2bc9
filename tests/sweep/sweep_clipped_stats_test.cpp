// Unpaired intervals clipped to a metric's declared range, computed here by
// hand: steps in [0, max_steps of each point], wall_seconds ≥ 0, value
// unbounded. The clipped end is named (sweep.json `clipped`, `range`) and
// summary.csv's interval cell says the range; an interval within the range
// is left as it was and its files keep their keys of old.
#include <gtest/gtest.h>

#include <cmath>

#include "paired_stats.h"
#include "point_run.h"
#include "sweep_stats.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

Json Row(std::size_t index, double steps, double wall, double value) {
  Json row = Json::object();
  row["index"] = index;
  row["id"] = "p" + std::to_string(index);
  row["axes"] = {{"seed", index}};
  row["status"] = "step-limit";
  for (const auto& m : sweep::RowMetrics()) row[m] = nullptr;
  row["steps"] = steps;
  row["wall_seconds"] = wall;
  row["value"] = value;
  row["error"] = "";
  return row;
}

Json ConfigWithMaxSteps(int max_steps) { return Json{{"game", {{"schedule", {{"max_steps", max_steps}}}}}}; }

TEST(SweepClippedStats, IntervalsBeyondTheDeclaredRangeAreClippedAndNamed) {
  sweep::SweepFile file;
  file.group_by = {};
  file.metrics = {"steps", "wall_seconds", "value"};
  // Steps 70, 70, 50 of at most 70 (one point at most 80 would widen it);
  // wall times near 0 with a wide spread; values unbounded.
  const std::vector<Json> rows{Row(0, 70, 0.01, -5), Row(1, 70, 0.02, 1), Row(2, 50, 0.5, 9)};
  const std::vector<Json> configs{ConfigWithMaxSteps(70), ConfigWithMaxSteps(70), ConfigWithMaxSteps(70)};
  const auto stats = sweep::Aggregate(file, rows, configs);
  ASSERT_EQ(stats.size(), 3u);
  // By hand: mean m, s the sample std, half-width t(0.975, 2) s / √3, with
  // the t quantile of 2 degrees of freedom in closed form, (2p − 1)/√(2p(1 − p)).
  const double t = (2 * 0.975 - 1) / std::sqrt(2 * 0.975 * 0.025);
  auto interval = [t](std::vector<double> xs) {
    const double m = (xs[0] + xs[1] + xs[2]) / 3;
    double ss = 0;
    for (double x : xs) ss += (x - m) * (x - m);
    const double half = t * std::sqrt(ss / 2) / std::sqrt(3.0);
    return std::pair{m - half, m + half};
  };
  const auto [steps_low, steps_high] = interval({70, 70, 50});
  ASSERT_GT(steps_high, 70);
  EXPECT_NEAR(*stats[0].low, steps_low, 1e-9);
  EXPECT_EQ(*stats[0].high, 70.0);
  EXPECT_EQ(stats[0].clipped, std::vector<std::string>{"ci95_high"});
  ASSERT_TRUE(stats[0].range.has_value());
  EXPECT_EQ(stats[0].range->low, 0.0);
  EXPECT_EQ(stats[0].range->high, 70.0);
  const auto [wall_low, wall_high] = interval({0.01, 0.02, 0.5});
  ASSERT_LT(wall_low, 0);
  EXPECT_EQ(*stats[1].low, 0.0);
  EXPECT_NEAR(*stats[1].high, wall_high, 1e-12);
  EXPECT_EQ(stats[1].clipped, std::vector<std::string>{"ci95_low"});
  const auto [value_low, value_high] = interval({-5, 1, 9});
  EXPECT_NEAR(*stats[2].low, value_low, 1e-9);
  EXPECT_NEAR(*stats[2].high, value_high, 1e-9);
  EXPECT_TRUE(stats[2].clipped.empty());
  EXPECT_FALSE(stats[2].range.has_value());

  // summary.csv: the columns of old, the interval cell says the range.
  const auto lines = Lines(sweep::SummaryCsv(file, stats));
  EXPECT_EQ(lines[0], "metric,n,mean,median,std,ci95_low,ci95_high,interval");
  EXPECT_NE(lines[1].find(",70,\"student-t 95%, n=3, clipped to the metric's range [0, 70]\""), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("0,"), std::string::npos);
  EXPECT_NE(lines[2].find("clipped to the metric's range [0, inf]"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find("\"student-t 95%, n=3\""), std::string::npos) << lines[3];
  // sweep.json: range and clipped only where an end was clipped.
  const Json json = sweep::StatisticsJson(stats);
  EXPECT_EQ(json[0]["range"].dump(), "[0.0,70.0]");
  EXPECT_EQ(json[0]["clipped"].dump(), R"(["ci95_high"])");
  EXPECT_EQ(json[1]["range"].dump(), "[0.0,null]");
  EXPECT_FALSE(json[2].contains("range"));
  EXPECT_FALSE(json[2].contains("clipped"));
  EXPECT_NE(sweep::SummaryTable(file, stats).find("[" + sweep::Shortest(steps_low) + ", 70] clipped"), std::string::npos);

  // Without configs (gig plot reading rows alone), nothing is clipped.
  EXPECT_TRUE(sweep::Aggregate(file, rows)[0].clipped.empty());
  // The range is the widest of the group's points: one allowing 80 steps.
  const auto wider = sweep::Aggregate(file, rows, {ConfigWithMaxSteps(70), ConfigWithMaxSteps(80), ConfigWithMaxSteps(70)});
  EXPECT_NEAR(*wider[0].high, std::min(steps_high, 80.0), 1e-9);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::testing
