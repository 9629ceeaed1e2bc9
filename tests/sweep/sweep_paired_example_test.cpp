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
#include "paired_truth.h"
#include "svg_layout.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace {

bool Near(double got, double want, double rel) { return std::fabs(got - want) <= rel * std::max(1.0, std::fabs(want)); }

struct Truth {
  std::size_t n = 0;
  double mean = 0, low = 0, high = 0, median = 0;
  std::size_t secure_better = 0, naive_better = 0, ties = 0;
  WilcoxonTruth wilcoxon;
};

Truth Recompute(const std::vector<double>& d, bool higher_is_better) {
  Truth t;
  t.n = d.size();
  for (double x : d) t.mean += x / static_cast<double>(t.n);
  double ss = 0;
  for (double x : d) ss += (x - t.mean) * (x - t.mean);
  const double half = TQuantile975ByBisection(static_cast<int>(t.n) - 1) * std::sqrt(ss / (t.n - 1)) / std::sqrt(t.n);
  t.low = t.mean - half;
  t.high = t.mean + half;
  std::vector<double> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  t.median = t.n % 2 ? sorted[t.n / 2] : (sorted[t.n / 2 - 1] + sorted[t.n / 2]) / 2;
  for (double x : d) {
    if (x == 0) ++t.ties;
    else if ((x > 0) == higher_is_better) ++t.secure_better;
    else ++t.naive_better;
  }
  t.wilcoxon = WilcoxonByEnumeration(d);
  return t;
}

TEST(SweepPairedExample, NaiveAgainstSecureRecomputedFromTheRows) {
  const std::string dir = TempDir("sweep-paired-example");
  std::string text = ReadText(ExamplePath("sweep/paired.yaml"));
  const std::size_t at = text.find("max_steps: 15");
  ASSERT_NE(at, std::string::npos) << "the example's max_steps changed; derive the test's sweep anew";
  text.replace(at, 13, "max_steps: 5");
  WriteText(dir + "/paired.yaml", text);
  const CommandResult r = RunGig("sweep " + dir + "/paired.yaml -o " + dir + "/out -q");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("paired by seed: a = secure, b = naive"), std::string::npos) << r.output;

  // sweep.csv: per design and seed, each metric.
  const std::string rows = ReadText(dir + "/out/sweep.csv");
  const auto design = Column(rows, "game.players[0].anticipates");
  const auto seed = Column(rows, "seed");
  const auto status = Column(rows, "status");
  const std::vector<std::string> metrics{"value", "follower_value", "steps", "wall_seconds"};
  std::map<std::string, std::map<int, std::map<std::string, double>>> by;  // design -> seed -> metric
  for (std::size_t i = 0; i < design.size(); ++i) {
    ASSERT_TRUE(status[i] == "converged" || status[i] == "step-limit") << "row " << i << ": " << status[i];
    for (const auto& m : metrics) by[design[i] == "none" ? "naive" : "secure"][std::stoi(seed[i])][m] = std::stod(Column(rows, m)[i]);
  }
  ASSERT_EQ(by["naive"].size(), 10u);
  ASSERT_EQ(by["secure"].size(), 10u);

  const Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  ASSERT_TRUE(doc.contains("paired_statistics"));
  EXPECT_EQ(doc["pairing"]["pair_by"], "seed");
  const std::string summary = ReadText(dir + "/out/summary.csv");
  const auto metric_cells = Column(summary, "metric");
  const auto side_a = Column(summary, "side_a");
  for (const auto& m : metrics) {
    std::vector<double> d;
    for (const auto& [s, secure] : by["secure"]) d.push_back(secure.at(m) - by["naive"].at(s).at(m));
    const bool higher = m == "value" || m == "follower_value";
    const Truth t = Recompute(d, higher);
    const Json* got = nullptr;
    for (const auto& p : doc["paired_statistics"])
      if (p["metric"] == m) got = &p;
    ASSERT_NE(got, nullptr) << m;
    EXPECT_EQ((*got)["comparison"]["names"].dump(), R"(["secure","naive"])");
    EXPECT_EQ((*got)["pairs"].get<std::size_t>(), 10u) << m;
    EXPECT_EQ((*got)["a_better"].get<std::size_t>(), t.secure_better) << m;
    EXPECT_EQ((*got)["b_better"].get<std::size_t>(), t.naive_better) << m;
    EXPECT_EQ((*got)["ties"].get<std::size_t>(), t.ties) << m;
    EXPECT_TRUE(Near((*got)["mean"].get<double>(), t.mean, 1e-9)) << m;
    EXPECT_TRUE(Near((*got)["median"].get<double>(), t.median, 1e-9)) << m;
    // Steps may be clipped to [−5, 5]; no other metric declares a range.
    const double low = m == "steps" ? std::max(t.low, -5.0) : t.low, high = m == "steps" ? std::min(t.high, 5.0) : t.high;
    EXPECT_TRUE(Near((*got)["ci95_low"].get<double>(), low, 1e-9)) << m << " " << (*got)["ci95_low"] << " " << low;
    EXPECT_TRUE(Near((*got)["ci95_high"].get<double>(), high, 1e-9)) << m << " " << (*got)["ci95_high"] << " " << high;
    EXPECT_EQ((*got)["range"].is_null(), m != "steps") << m;
    EXPECT_EQ((*got)["wilcoxon"]["n"].get<std::size_t>(), t.wilcoxon.n) << m;
    if (t.wilcoxon.n == 0) {
      EXPECT_TRUE((*got)["wilcoxon"]["p"].is_null()) << m;
    } else {
      EXPECT_EQ((*got)["wilcoxon"]["method"].get<std::string>().rfind("exact", 0), 0u) << m;
      EXPECT_TRUE(Near((*got)["wilcoxon"]["p"].get<double>(), t.wilcoxon.p, 1e-9)) << m;
      EXPECT_TRUE(Near((*got)["wilcoxon"]["w_plus"].get<double>(), t.wilcoxon.w_plus, 1e-9)) << m;
    }
    // The median's bootstrap interval holds values the median of a resample can take.
    EXPECT_GE((*got)["median_ci95_low"].get<double>(), *std::min_element(d.begin(), d.end())) << m;
    EXPECT_LE((*got)["median_ci95_high"].get<double>(), *std::max_element(d.begin(), d.end())) << m;
    // summary.csv's paired row: the same numbers to its 6 significant digits.
    std::size_t row = metric_cells.size();
    for (std::size_t i = 0; i < metric_cells.size(); ++i)
      if (metric_cells[i] == m && side_a[i] == "secure") row = i;
    ASSERT_LT(row, metric_cells.size()) << m;
    auto cell = [&](const char* column) { return Column(summary, column)[row]; };
    EXPECT_EQ(cell("side_b"), "naive");
    EXPECT_EQ(cell("n"), "10");
    EXPECT_EQ(cell("interval"), "paired student-t 95%, n=10");
    EXPECT_TRUE(Near(std::stod(cell("mean")), t.mean, 1e-5)) << m;
    EXPECT_TRUE(Near(std::stod(cell("ci95_low")), low, 1e-5)) << m;
    EXPECT_TRUE(Near(std::stod(cell("ci95_high")), high, 1e-5)) << m;
    EXPECT_EQ(cell("a_better"), std::to_string(t.secure_better));
    EXPECT_EQ(cell("b_better"), std::to_string(t.naive_better));
    EXPECT_EQ(cell("ties"), std::to_string(t.ties));
    if (t.wilcoxon.n > 0) EXPECT_TRUE(Near(std::stod(cell("wilcoxon_p")), t.wilcoxon.p, 1e-5)) << m;
  }

  // The figures speak the MAS game's language as its run.json states it:
  // follower_value is "λ₂ under the worst anticipated attack", never the raw key.
  const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0 && std::filesystem::exists(kFont)) {
    const CommandResult plot = RunGig("plot " + dir + "/out/sweep.json --metric follower_value -o " + dir + "/fig");
    ASSERT_EQ(plot.status, 0) << plot.output;
    const auto point = *std::filesystem::directory_iterator(dir + "/out/points");
    const Json run = Json::parse(ReadText(point.path().string() + "/run.json"));
    const std::string key = run["value_name"], symbol = run["language"]["value_symbol"];
    std::string outcome = run["language"]["follower_outcome"];
    ASSERT_EQ(outcome.rfind(key + " ", 0), 0u) << outcome;
    outcome = symbol + outcome.substr(key.size());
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
