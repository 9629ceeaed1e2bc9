// examples/sweep/paired.yaml, naive against secure over 10 generated
// networks paired by seed, run with 5 steps instead of 15 (the same sweep,
// a third of the time): its paired summary is recomputed here from
// sweep.csv with the test's own formulas (differences, the t quantile from
// the closed-form t distribution, the exact Wilcoxon p by enumeration, the
// counts) and must agree with sweep.json to 1e-9 and with summary.csv to its
// 6 digits. And a sweep of repeats of a deterministic config warns of its
// zero-width intervals, while a sweep without pairing writes no paired column.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "gig/game.h"
#include "paired_example_check.h"
#include "svg_layout.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

TEST(SweepPairedExample, NaiveAgainstSecureRecomputedFromTheRows) {
  const std::string dir = TempDir("sweep-paired-example");
  RunPairedExampleInFiveSteps("paired.yaml", dir);
  if (HasFatalFailure()) return;

  ExpectPairedStatisticsOfTheRows(dir + "/out", {"value", "follower_value", "steps", "wall_seconds"}, 10, 5);

  // The figures speak the assessed follower's words (ψ from its config):
  // follower_value is "λ₂ under the worst 1-link attack", never the raw key
  // nor the game's general "worst anticipated attack".
  const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0 && std::filesystem::exists(kFont)) {
    const CommandResult plot = RunGig("plot " + dir + "/out/sweep.json --metric follower_value -o " + dir + "/fig");
    ASSERT_EQ(plot.status, 0) << plot.output;
    const auto point = *std::filesystem::directory_iterator(dir + "/out/points");
    const Json run = Json::parse(ReadText(point.path().string() + "/run.json"));
    const std::string symbol = run["language"]["value_symbol"];
    ASSERT_EQ(run["config"]["assess"]["plugin"], "jamming-exact");
    const std::string outcome =
        symbol + " under the worst " + std::to_string(run["config"]["assess"]["budget"].get<int>()) + "-link attack";
    EXPECT_EQ(Json::parse(ReadText(dir + "/out/sweep.json"))["follower_words"], outcome.substr(symbol.size() + 1));
    const FontMetrics font(kFont);
    for (const char* figure : {"follower_value-vs-axis", "follower_value-per-group", "follower_value-slope-secure-vs-naive"}) {
      const SvgLayout l = ReadSvgLayout(ReadText(dir + "/fig/" + figure + ".svg"), font);
      EXPECT_EQ(YLabelText(l), outcome) << figure;
    }
    const std::string differences = ReadText(dir + "/fig/follower_value-differences.svg");
    EXPECT_EQ(YLabelText(ReadSvgLayout(differences, font)), "Δ " + outcome);
    EXPECT_NE(differences.find(">secure − naive<"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(SweepPairedExample, RepeatsOfADeterministicConfigWarnOfZeroWidthIntervals) {
  const std::string dir = TempDir("sweep-zero-width");
  WriteText(dir + "/s.yaml",
            "generator: {plugin: test-finite-generator, actions: 3, max_steps: 40}\n"
            "seeds: {from: 1, to: 2}\nrepeat: 3\ngroup_by: [seed]\nmetrics: [value]\n");
  const CommandResult r = RunGig("sweep " + dir + "/s.yaml -o " + dir + "/out -q", kTestPlugins);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("gig sweep: warning: group {\"seed\":1}, value: all 3 values are"), std::string::npos) << r.output;
  const Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  ASSERT_TRUE(doc.contains("warnings"));
  EXPECT_EQ(doc["warnings"].size(), 2u);  // seeds 1 and 2
  EXPECT_NE(doc["warnings"][1].get<std::string>().find("so the 95% interval has zero width"), std::string::npos);
  // Without pairing: no paired keys, and summary.csv has its columns of old.
  EXPECT_FALSE(doc.contains("pairing"));
  EXPECT_FALSE(doc.contains("paired_statistics"));
  EXPECT_EQ(Lines(ReadText(dir + "/out/summary.csv"))[0], "seed,metric,n,mean,median,std,ci95_low,ci95_high,interval");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
