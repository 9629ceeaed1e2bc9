// Paired statistics of a sweep's comparisons (sweep_pairing.h): per
// comparison, group and metric, over the pairs whose two points finished and
// recorded the metric, the differences d = a − b: their mean with a paired
// Student-t 95 % interval, their median with a bootstrap 95 % interval, the
// Wilcoxon signed-rank p-value, and how often each side is better. Intervals
// are clipped to the range the metric declares for a difference.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "paired_math.h"
#include "sweep_plan.h"
#include "sweep_stats.h"

namespace gig::sweep {

inline constexpr const char* kPairedIntervalMethod = "paired student-t 95%";

// value and follower_value: higher is better (the games maximise them); the others: lower.
bool HigherIsBetter(const std::string& metric);

struct PairedStatistic {
  std::size_t comparison = 0;  // its index in the sweep file's pairing
  Json side_a, side_b;         // the values compared
  std::string name_a, name_b;  // their names (compare.names), else their text
  Json group;                  // {stratum axis: value}
  std::string metric;
  std::size_t n = 0;           // complete pairs
  std::vector<Json> incomplete;  // pair_by values of the pairs left out (a side unfinished or without the metric)
  std::optional<double> mean, median, stddev, low, high;  // of d; low, high: the paired t interval
  std::optional<double> median_low, median_high;          // the bootstrap interval of the median
  std::optional<Range> range;  // the declared range of d (both ends finite), when there is one
  std::vector<std::string> clipped;  // the interval ends clipped to the range: ci95_low, median_ci95_high, ...
  std::size_t a_better = 0, b_better = 0, ties = 0;
  WilcoxonResult wilcoxon;
};

// Comparisons in the sweep file's order, then groups in order of their first
// point, then metrics. `configs`: every point's config as run, in point
// order (none: no declared ranges).
std::vector<PairedStatistic> AggregatePaired(const SweepPlan& plan, const std::vector<Json>& rows,
                                             const std::vector<Json>& configs);

// Zero-width intervals (n ≥ 2 equal differences) and pairs left out.
std::vector<std::string> PairedWarnings(const SweepFile& file, const std::vector<PairedStatistic>& paired);

// The columns summary.csv gains after `interval` when the sweep pairs.
const std::vector<std::string>& PairedColumns();
// summary.csv of a pairing sweep: the unpaired rows (their cells as without
// pairing, the paired columns empty but `warning`), then one row per paired
// statistic: the stratum's group cells (the compare axis and pair_by
// empty), n = pairs, mean, median, std and ci95 of the differences.
std::string PairedSummaryCsv(const SweepFile& file, const std::vector<Statistic>& stats,
                             const std::vector<PairedStatistic>& paired);
// The paired statistics as an aligned text table for the terminal.
std::string PairedTable(const SweepFile& file, const std::vector<PairedStatistic>& paired);
Json PairedStatisticsJson(const std::vector<PairedStatistic>& paired);
// sweep.json's `pairing`: the comparisons and the methods, stated.
Json PairingJson(const SweepFile& file);

}  // namespace gig::sweep
