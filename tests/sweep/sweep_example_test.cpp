// examples/sweep/anticipation.yaml, the campaign example of the docs, runs as
// the docs say, and its numbers obey what they must: a cut never raises λ₂,
// and summary.csv's means are the means of sweep.csv's rows.
#include <gtest/gtest.h>

#include <map>

#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

TEST(SweepExample, AnticipationComparesNaiveAndSecureOverSeededNetworks) {
  const std::string dir = TempDir("sweep-example");
  const CommandResult r =
      RunGig("sweep " + ExamplePath("sweep/anticipation.yaml") + " -o " + dir + "/out -q");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string rows = ReadText(dir + "/out/sweep.csv");
  const std::vector<std::string> anticipates = Column(rows, "game.players[0].anticipates");
  const std::vector<std::string> value = Column(rows, "value");
  const std::vector<std::string> attacked = Column(rows, "follower_value");
  ASSERT_EQ(anticipates.size(), 12u);  // 2 designs × 6 seeds
  std::map<std::string, std::pair<double, int>> sum;  // per design: Σ value, points
  for (std::size_t i = 0; i < value.size(); ++i) {
    // λ₂ under the worst single cut is at most λ₂ (interlacing), to rounding.
    EXPECT_LE(std::stod(attacked[i]), std::stod(value[i]) + 1e-9) << "row " << i;
    sum[anticipates[i]].first += std::stod(value[i]);
    sum[anticipates[i]].second += 1;
  }
  ASSERT_EQ(sum.size(), 2u);
  EXPECT_EQ(sum.count("none"), 1u);
  const std::string summary = ReadText(dir + "/out/summary.csv");
  const std::vector<std::string> group = Column(summary, "game.players[0].anticipates");
  const std::vector<std::string> metric = Column(summary, "metric");
  const std::vector<std::string> mean = Column(summary, "mean");
  int checked = 0;
  for (std::size_t i = 0; i < group.size(); ++i) {
    if (metric[i] != "value") continue;
    const auto& [total, n] = sum.at(group[i]);
    EXPECT_EQ(n, 6);
    EXPECT_NEAR(std::stod(mean[i]), total / n, 1e-5 * std::max(1.0, total / n)) << group[i];
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
