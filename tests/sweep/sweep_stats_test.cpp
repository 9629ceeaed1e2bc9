// The statistics of a sweep against values computed here by hand, and the
// t quantiles against a printed table.
#include <gtest/gtest.h>

#include <cmath>

#include "point_run.h"
#include "sweep_stats.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using sweep::Aggregate;
using sweep::StudentT975;

TEST(SweepStats, TQuantilesMatchTheTable) {
  // t_{0.975} from a standard table (e.g. NIST/SEMATECH e-Handbook, 1.3.6.7.2).
  EXPECT_NEAR(StudentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(StudentT975(2), 4.303, 1e-3);
  EXPECT_NEAR(StudentT975(3), 3.182, 1e-3);
  EXPECT_NEAR(StudentT975(4), 2.776, 1e-3);
  EXPECT_NEAR(StudentT975(9), 2.262, 1e-3);
  EXPECT_NEAR(StudentT975(29), 2.045, 1e-3);
}

Json Row(std::size_t index, int group, const char* status, Json value) {
  Json row = Json::object();
  row["index"] = index;
  row["id"] = "p" + std::to_string(index);
  row["axes"] = {{"g", group}, {"seed", index}};
  row["status"] = status;
  for (const auto& m : sweep::RowMetrics()) row[m] = nullptr;
  row["value"] = value;
  row["error"] = "";
  return row;
}

TEST(SweepStats, MeanMedianStdAndStudentTIntervalByGroup) {
  sweep::SweepFile file;
  file.group_by = {"g"};
  file.metrics = {"value"};
  const std::vector<Json> rows{
      Row(0, 1, "converged", 1.0), Row(1, 1, "step-limit", 4.0), Row(2, 1, "solver-failures", 2.0),
      Row(3, 1, "converged", 3.0),
      Row(4, 1, "aborted", 100.0),    // failed: not counted
      Row(5, 1, "pending", nullptr),  // not run
      Row(6, 2, "converged", 7.5),    // a group of one
      Row(7, 3, "failed", nullptr),   // a group of none
  };
  const auto stats = Aggregate(file, rows);
  ASSERT_EQ(stats.size(), 3u);
  // Group 1: 1, 2, 3, 4: mean 2.5, median 2.5, s = sqrt(5/3), half-width t_{3} s / 2.
  const auto& g1 = stats[0];
  EXPECT_EQ(g1.group.dump(), R"({"g":1})");
  EXPECT_EQ(g1.n, 4u);
  EXPECT_DOUBLE_EQ(*g1.mean, 2.5);
  EXPECT_DOUBLE_EQ(*g1.median, 2.5);
  const double s = std::sqrt(5.0 / 3.0);
  EXPECT_NEAR(*g1.stddev, s, 1e-12);
  EXPECT_NEAR(*g1.low, 2.5 - 3.182446305284263 * s / 2, 1e-9);
  EXPECT_NEAR(*g1.high, 2.5 + 3.182446305284263 * s / 2, 1e-9);
  // A group of one has a mean, no spread and no interval.
  EXPECT_EQ(stats[1].n, 1u);
  EXPECT_DOUBLE_EQ(*stats[1].mean, 7.5);
  EXPECT_FALSE(stats[1].stddev.has_value());
  EXPECT_FALSE(stats[1].low.has_value());
  // A group with no finished point: nothing at all.
  EXPECT_EQ(stats[2].n, 0u);
  EXPECT_FALSE(stats[2].mean.has_value());

  // summary.csv says the method and n where there is an interval, and leaves the cells empty otherwise.
  const auto lines = Lines(sweep::SummaryCsv(file, stats));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "g,metric,n,mean,median,std,ci95_low,ci95_high,interval");
  EXPECT_NE(lines[1].find("\"student-t 95%, n=4\""), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2], "2,value,1,7.5,7.5,,,,");
  EXPECT_EQ(lines[3], "3,value,0,,,,,,");
  EXPECT_NE(sweep::SummaryTable(file, stats).find("- (n=1)"), std::string::npos);
}

TEST(SweepStats, OddCountMedianIsTheMiddleValue) {
  sweep::SweepFile file;
  file.metrics = {"value"};
  const auto stats = Aggregate(file, {Row(0, 1, "converged", 9.0), Row(1, 1, "converged", 1.0), Row(2, 1, "converged", 2.0)});
  ASSERT_EQ(stats.size(), 1u);  // no group_by: one group
  EXPECT_DOUBLE_EQ(*stats[0].median, 2.0);
  EXPECT_DOUBLE_EQ(*stats[0].mean, 4.0);
}

}  // namespace
}  // namespace gig::testing
