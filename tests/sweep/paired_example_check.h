// The check both paired examples (examples/sweep/paired.yaml, node_attack.yaml)
// must pass: a naive-against-secure sweep's paired summary recomputed from
// its sweep.csv with the test's own formulas (the differences, the t
// quantile from the closed-form t distribution, the exact Wilcoxon p by
// enumeration, the counts), against sweep.json to 1e-9 and summary.csv to
// its 6 digits.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "gig/game.h"
#include "paired_truth.h"
#include "sweep_test_helpers.h"

namespace gig::testing {

// Runs examples/sweep/<file> with its 15 steps cut to 5 (the statistics,
// not the designs' convergence, are under test) into <dir>/out, and checks
// that it pairs secure against naive by seed.
inline void RunPairedExampleInFiveSteps(const std::string& file, const std::string& dir) {
  std::string text = ReadText(ExamplePath("sweep/" + file));
  const std::size_t at = text.find("max_steps: 15");
  ASSERT_NE(at, std::string::npos) << "the example's max_steps changed; derive the test's sweep anew";
  text.replace(at, 13, "max_steps: 5");
  WriteText(dir + "/" + file, text);
  const CommandResult r = RunGig("sweep " + dir + "/" + file + " -o " + dir + "/out -q");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("paired by seed: a = secure, b = naive"), std::string::npos) << r.output;
}

inline bool NearRelative(double got, double want, double rel) {
  return std::fabs(got - want) <= rel * std::max(1.0, std::fabs(want));
}

struct PairedTruth {
  std::size_t n = 0;
  double mean = 0, low = 0, high = 0, median = 0;
  std::size_t a_better = 0, b_better = 0, ties = 0;
  WilcoxonTruth wilcoxon;
};

inline PairedTruth RecomputePaired(const std::vector<double>& d, bool higher_is_better) {
  PairedTruth t;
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
    else if ((x > 0) == higher_is_better) ++t.a_better;
    else ++t.b_better;
  }
  t.wilcoxon = WilcoxonByEnumeration(d);
  return t;
}

// The per-seed rows of `out` (a sweep over seeds 1 … seeds of the axis
// game.players[0].anticipates, naive = "none"): design -> seed -> metric.
using DesignRows = std::map<std::string, std::map<int, std::map<std::string, double>>>;

inline DesignRows ReadDesignRows(const std::string& out, const std::vector<std::string>& metrics) {
  const std::string rows = ReadText(out + "/sweep.csv");
  const auto design = Column(rows, "game.players[0].anticipates");
  const auto seed = Column(rows, "seed");
  const auto status = Column(rows, "status");
  DesignRows by;
  for (std::size_t i = 0; i < design.size(); ++i) {
    EXPECT_TRUE(status[i] == "converged" || status[i] == "step-limit") << "row " << i << ": " << status[i];
    for (const auto& m : metrics) by[design[i] == "none" ? "naive" : "secure"][std::stoi(seed[i])][m] = std::stod(Column(rows, m)[i]);
  }
  return by;
}

// secure − naive of every metric, recomputed from the rows, against
// sweep.json's paired_statistics and summary.csv's paired rows. `max_steps`
// bounds the steps' differences (their declared range); no other metric
// declares one.
inline void ExpectPairedStatisticsOfTheRows(const std::string& out, const std::vector<std::string>& metrics,
                                            std::size_t pairs, int max_steps) {
  const DesignRows by = ReadDesignRows(out, metrics);
  ASSERT_EQ(by.at("naive").size(), pairs);
  ASSERT_EQ(by.at("secure").size(), pairs);
  const Json doc = Json::parse(ReadText(out + "/sweep.json"));
  ASSERT_TRUE(doc.contains("paired_statistics"));
  EXPECT_EQ(doc["pairing"]["pair_by"], "seed");
  const std::string summary = ReadText(out + "/summary.csv");
  const auto metric_cells = Column(summary, "metric");
  const auto side_a = Column(summary, "side_a");
  const std::string n_text = std::to_string(pairs);
  for (const auto& m : metrics) {
    std::vector<double> d;
    for (const auto& [s, secure] : by.at("secure")) d.push_back(secure.at(m) - by.at("naive").at(s).at(m));
    const bool higher = m == "value" || m == "follower_value";
    const PairedTruth t = RecomputePaired(d, higher);
    const Json* got = nullptr;
    for (const auto& p : doc["paired_statistics"])
      if (p["metric"] == m) got = &p;
    ASSERT_NE(got, nullptr) << m;
    EXPECT_EQ((*got)["comparison"]["names"].dump(), R"(["secure","naive"])");
    EXPECT_EQ((*got)["pairs"].get<std::size_t>(), pairs) << m;
    EXPECT_EQ((*got)["a_better"].get<std::size_t>(), t.a_better) << m;
    EXPECT_EQ((*got)["b_better"].get<std::size_t>(), t.b_better) << m;
    EXPECT_EQ((*got)["ties"].get<std::size_t>(), t.ties) << m;
    EXPECT_TRUE(NearRelative((*got)["mean"].get<double>(), t.mean, 1e-9)) << m;
    EXPECT_TRUE(NearRelative((*got)["median"].get<double>(), t.median, 1e-9)) << m;
    const double bound = max_steps;
    const bool steps = m == "steps";
    const double low = steps ? std::max(t.low, -bound) : t.low, high = steps ? std::min(t.high, bound) : t.high;
    EXPECT_TRUE(NearRelative((*got)["ci95_low"].get<double>(), low, 1e-9)) << m << " " << (*got)["ci95_low"] << " " << low;
    EXPECT_TRUE(NearRelative((*got)["ci95_high"].get<double>(), high, 1e-9)) << m << " " << (*got)["ci95_high"] << " " << high;
    EXPECT_EQ((*got)["range"].is_null(), !steps) << m;
    EXPECT_EQ((*got)["wilcoxon"]["n"].get<std::size_t>(), t.wilcoxon.n) << m;
    if (t.wilcoxon.n == 0) {
      EXPECT_TRUE((*got)["wilcoxon"]["p"].is_null()) << m;
    } else {
      EXPECT_EQ((*got)["wilcoxon"]["method"].get<std::string>().rfind("exact", 0), 0u) << m;
      EXPECT_TRUE(NearRelative((*got)["wilcoxon"]["p"].get<double>(), t.wilcoxon.p, 1e-9)) << m;
      EXPECT_TRUE(NearRelative((*got)["wilcoxon"]["w_plus"].get<double>(), t.wilcoxon.w_plus, 1e-9)) << m;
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
    EXPECT_EQ(cell("n"), n_text);
    EXPECT_EQ(cell("interval"), "paired student-t 95%, n=" + n_text);
    EXPECT_TRUE(NearRelative(std::stod(cell("mean")), t.mean, 1e-5)) << m;
    EXPECT_TRUE(NearRelative(std::stod(cell("ci95_low")), low, 1e-5)) << m;
    EXPECT_TRUE(NearRelative(std::stod(cell("ci95_high")), high, 1e-5)) << m;
    EXPECT_EQ(cell("a_better"), std::to_string(t.a_better));
    EXPECT_EQ(cell("b_better"), std::to_string(t.b_better));
    EXPECT_EQ(cell("ties"), std::to_string(t.ties));
    if (t.wilcoxon.n > 0) EXPECT_TRUE(NearRelative(std::stod(cell("wilcoxon_p")), t.wilcoxon.p, 1e-5)) << m;
  }
}

}  // namespace gig::testing
