// Paired comparisons in a sweep file: what is refused before anything runs
// (with the key named), and the paired statistics of given rows: counts by
// each metric's better direction, clipping to a declared range, zero-width
// warnings and pairs left out.
#include <gtest/gtest.h>

#include "paired_stats.h"
#include "paired_truth.h"
#include "sweep_file.h"
#include "sweep_pairing.h"
#include "sweep_plan.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using sweep::LoadSweepFile;
using sweep::MakePlan;

const std::string kHead =
    "generator: {plugin: test-finite-generator, actions: 3, max_steps: 60}\n"
    "seeds: {from: 1, to: 4}\n"
    "set:\n  game.schedule.tolerance: [0.001, 0.1]\n";

std::string SweepFileWith(const std::string& name, const std::string& body) {
  const std::string dir = TempDir("pairing-" + name);
  WriteText(dir + "/s.yaml", body);
  return dir + "/s.yaml";
}

// The ConfigError's text for a sweep file whose file or plan must be refused.
std::string ErrorOf(const std::string& body) {
  try {
    MakePlan(LoadSweepFile(SweepFileWith("error", body)));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPairing, RefusesWhatCannotBePairedNamingTheKey) {
  const std::string compare = "compare: [[0.1, 0.001]]\n";
  EXPECT_NE(ErrorOf(kHead + "pair_by: sead\n" + compare).find("pair_by: 'sead' is not an axis; the axes are game.schedule.tolerance, seed"),
            std::string::npos) << ErrorOf(kHead + "pair_by: sead\n" + compare);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\n").find("pair_by: pair_by needs `compare`"), std::string::npos);
  EXPECT_NE(ErrorOf(kHead + compare).find("compare: compare needs `pair_by`"), std::string::npos);
  // A side that is no value of the axis: at its place, with the values.
  const std::string bad_side = ErrorOf(kHead + "pair_by: seed\ncompare: {axis: game.schedule.tolerance, pairs: [[0.1, 0.5]]}\n");
  EXPECT_NE(bad_side.find(":6: compare.pairs[0][1]: '0.5' is not a value of axis 'game.schedule.tolerance'; its values are 0.001, 0.1"),
            std::string::npos) << bad_side;
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: [[0.1, 0.7]]\n").find("compare[0][1]: '0.7' is not a value of any axis"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: {axis: game.schedule.tolerence, pairs: [[0.1, 0.001]]}\n")
                .find("compare.axis: 'game.schedule.tolerence' is not an axis"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: {axis: seed, pairs: [[1, 2]]}\n").find("compare.axis: 'seed' is also pair_by"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: [[0.1, 0.1]]\n").find("compare[0]: compares '0.1' with itself"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: [[0.1]]\n").find("compare[0]: expected a pair of values [a, b]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: {axis: game.schedule.tolerance, names: [fine], pairs: [[fine, fine]]}\n")
                .find("compare.names: expected a name per value of axis 'game.schedule.tolerance' (2: 0.001, 0.1), got 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "pair_by: seed\ncompare: {axis: game.schedule.tolerance, pairs: [[0.1, 0.001]], resample: 9}\n")
                .find("compare.resample: unknown key 'resample'; did you mean 'resamples'?"),
            std::string::npos);
  // Two points of one side per seed: the axis that varies within the pair is named.
  const std::string varies = ErrorOf(kHead + "  game.schedule.max_steps: [10, 20]\npair_by: seed\ncompare: [[0.1, 0.001]]\n"
                                     "group_by: [game.schedule.tolerance]\n");
  EXPECT_NE(varies.find("pair_by: seed 1 has two points of '0.001'"), std::string::npos) << varies;
  EXPECT_NE(varies.find("differ in 'game.schedule.max_steps'; add 'game.schedule.max_steps' to group_by"), std::string::npos) << varies;
  // ... which group_by resolves: a comparison per max_steps.
  EXPECT_EQ(ErrorOf(kHead + "  game.schedule.max_steps: [10, 20]\npair_by: seed\ncompare: [[0.1, 0.001]]\n"), "no error");
  // A seed with a point of one side only (zip can make it).
  const std::string unmatched = ErrorOf(
      "generator: {plugin: test-finite-generator}\nseeds: {from: 1, to: 3}\ncombine: zip\n"
      "set:\n  game.schedule.tolerance: [0.001, 0.1, 0.001]\npair_by: seed\ncompare: [[0.1, 0.001]]\n");
  EXPECT_NE(unmatched.find(":6: pair_by: seed 1 has a point of '0.001' but none of '0.1'"), std::string::npos) << unmatched;
}

TEST(SweepPairing, TheCompareAxisIsFoundFromTheValuesAndNamesNameThem) {
  const auto plan = MakePlan(LoadSweepFile(SweepFileWith("names",
      kHead + "pair_by: seed\ncompare: {axis: game.schedule.tolerance, names: [fine, coarse], pairs: [[coarse, fine], [0.001, coarse]]}\n")));
  const auto& p = plan.file.pairing;
  ASSERT_TRUE(p.enabled());
  EXPECT_EQ(p.axis, "game.schedule.tolerance");
  ASSERT_EQ(p.comparisons.size(), 2u);
  EXPECT_EQ(p.comparisons[0].a, 1u);
  EXPECT_EQ(p.comparisons[0].b, 0u);
  EXPECT_EQ(p.comparisons[1].a, 0u);  // a value and a name mixed
  EXPECT_EQ(sweep::SideName(plan.file, 1), "coarse");
  EXPECT_EQ(p.resamples, 10000);
  EXPECT_EQ(p.seed, 1u);
  const auto inferred = MakePlan(LoadSweepFile(SweepFileWith("inferred", kHead + "pair_by: seed\ncompare: [[0.1, 0.001]]\n")));
  EXPECT_EQ(inferred.file.pairing.axis, "game.schedule.tolerance");
  EXPECT_EQ(inferred.file.as_run["compare"]["pairs"].dump(), "[[0.1,0.001]]");
}

// Rows of the plan (tolerance 0.001: points 0-3, seeds 1-4; 0.1: points 4-7).
Json Row(const sweep::Point& p, const char* status, double value, double steps) {
  Json row = Json::object();
  row["index"] = p.index;
  row["id"] = p.id;
  row["axes"] = p.axes;
  row["status"] = status;
  for (const auto& m : sweep::RowMetrics()) row[m] = nullptr;
  row["value"] = value;
  row["steps"] = steps;
  row["error"] = "";
  return row;
}

struct Paired {
  sweep::SweepPlan plan;
  std::vector<sweep::PairedStatistic> stats;
};

Paired Aggregate(const std::vector<double>& fine_value, const std::vector<double>& coarse_value,
                 const std::vector<double>& fine_steps, const std::vector<double>& coarse_steps,
                 const std::vector<const char*>& coarse_status = {}) {
  Paired out{MakePlan(LoadSweepFile(SweepFileWith("rows", kHead + "metrics: [value, steps]\npair_by: seed\n"
      "compare: {axis: game.schedule.tolerance, names: [fine, coarse], pairs: [[coarse, fine]]}\n"))), {}};
  std::vector<Json> rows, configs;
  for (const auto& p : out.plan.points) {
    const std::size_t seed = p.index % 4;
    const bool coarse = p.index >= 4;
    const char* status = coarse && seed < coarse_status.size() ? coarse_status[seed] : "converged";
    rows.push_back(Row(p, status, coarse ? coarse_value[seed] : fine_value[seed], coarse ? coarse_steps[seed] : fine_steps[seed]));
    configs.push_back({{"game", {{"schedule", {{"max_steps", 10}}}}}});
  }
  out.stats = sweep::AggregatePaired(out.plan, rows, configs);
  return out;
}

TEST(SweepPairing, DifferencesCountsAndTheTIntervalClippedToTheRangeOfSteps) {
  // value: d = coarse − fine = 0, 1, 2, 3 (higher is better); steps: d = 10, 10, 10, 0 (lower is better).
  const Paired r = Aggregate({1, 1, 1, 1}, {1, 2, 3, 4}, {0, 0, 0, 0}, {10, 10, 10, 0});
  ASSERT_EQ(r.stats.size(), 2u);
  const auto& value = r.stats[0];
  EXPECT_EQ(value.metric, "value");
  EXPECT_EQ(value.name_a, "coarse");
  EXPECT_EQ(value.n, 4u);
  EXPECT_DOUBLE_EQ(*value.mean, 1.5);
  EXPECT_DOUBLE_EQ(*value.median, 1.5);
  EXPECT_EQ(value.a_better, 3u);
  EXPECT_EQ(value.b_better, 0u);
  EXPECT_EQ(value.ties, 1u);
  const double half = TQuantile975ByBisection(3) * std::sqrt(5.0 / 3.0) / 2;
  EXPECT_NEAR(*value.low, 1.5 - half, 1e-9);
  EXPECT_NEAR(*value.high, 1.5 + half, 1e-9);
  EXPECT_FALSE(value.range.has_value());  // value declares no range
  EXPECT_TRUE(value.clipped.empty());
  EXPECT_NEAR(*value.wilcoxon.p, WilcoxonByEnumeration({0, 1, 2, 3}).p, 1e-12);

  const auto& steps = r.stats[1];
  EXPECT_EQ(steps.a_better, 0u);  // more steps is worse
  EXPECT_EQ(steps.b_better, 3u);
  EXPECT_EQ(steps.ties, 1u);
  ASSERT_TRUE(steps.range.has_value());
  EXPECT_EQ(steps.range->low, -10);
  EXPECT_EQ(steps.range->high, 10);
  // mean 7.5, s = 5: the t interval 7.5 ± 3.18·5/2 runs past 10 and is clipped there, and flagged.
  EXPECT_GT(7.5 + TQuantile975ByBisection(3) * 5 / 2, 10);
  EXPECT_NEAR(*steps.low, 7.5 - TQuantile975ByBisection(3) * 5 / 2, 1e-9);
  EXPECT_EQ(*steps.high, 10);
  EXPECT_EQ(steps.clipped, std::vector<std::string>{"ci95_high"});
  const std::string csv = sweep::PairedSummaryCsv(r.plan.file, {}, r.stats);
  EXPECT_EQ(Column(csv, "clipped"), (std::vector<std::string>{"", "ci95_high"}));
  EXPECT_EQ(Column(csv, "side_a"), (std::vector<std::string>{"coarse", "coarse"}));
  EXPECT_EQ(Column(csv, "better"), (std::vector<std::string>{"higher", "lower"}));
  EXPECT_NE(sweep::PairedTable(r.plan.file, r.stats).find("[" ), std::string::npos);
  EXPECT_NE(sweep::PairedTable(r.plan.file, r.stats).find("clipped"), std::string::npos);
}

TEST(SweepPairing, EqualDifferencesWarnOfZeroWidthAndUnfinishedPairsAreLeftOut) {
  // value: d = 1 in every pair; seed 3's coarse point failed.
  const Paired r = Aggregate({1, 2, 3, 4}, {2, 3, 4, 5}, {1, 2, 3, 4}, {1, 2, 3, 5}, {"converged", "converged", "failed"});
  const auto& value = r.stats[0];
  EXPECT_EQ(value.n, 3u);
  ASSERT_EQ(value.incomplete.size(), 1u);
  EXPECT_EQ(value.incomplete[0].dump(), "3");
  EXPECT_EQ(*value.low, 1);
  EXPECT_EQ(*value.high, 1);
  const auto warnings = sweep::PairedWarnings(r.plan.file, r.stats);
  ASSERT_GE(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "coarse − fine, value: all 3 differences are 1, so the intervals have zero width");
  EXPECT_EQ(warnings[1], "coarse − fine, value: 1 pair(s) left out (seed 3): a side did not finish or did not record the metric");
  // And the groups' own statistics warn the same way.
  sweep::SweepFile file;
  file.metrics = {"value"};
  Json row = Json::object();
  row["status"] = "converged";
  row["value"] = 2.5;
  row["axes"] = Json::object();
  const auto stats = sweep::Aggregate(file, {row, row, row});
  const auto flat = sweep::ZeroWidthWarnings(stats);
  ASSERT_EQ(flat.size(), 1u);
  EXPECT_NE(flat[0].find("all points, value: all 3 values are 2.5, so the 95% interval has zero width"), std::string::npos);
}

}  // namespace
}  // namespace gig::testing
