// Statistics of a sweep's rows, grouped by axes: n, mean, median, standard
// deviation and a 95 % Student-t interval of the mean, for each metric.
// Only finished points count (converged, step-limit, solver-failures), and
// of them those that recorded the metric. A group of one has a mean and a
// median but no standard deviation and no interval; a group of none, nothing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep_file.h"

namespace gig::sweep {

inline constexpr const char* kIntervalMethod = "student-t 95%";

// The values a metric can take at a point whose config as run is `config`:
// steps in [0, game.schedule.max_steps]; solves, solver_failures,
// wall_seconds, epsilon ≥ 0; value and follower_value unbounded (±inf: open).
struct Range {
  double low, high;
};
Range MetricRange(const std::string& metric, const Json& config);

struct Statistic {
  Json group;          // {axis name: value} of the group_by axes
  std::string metric;
  std::size_t n = 0;
  std::optional<double> mean, median, stddev, low, high;  // low, high: the 95 % interval of the mean
  // The range the group's values can take (the least low and greatest high
  // of its points' MetricRange), which holds their mean too; the interval
  // ends beyond it are clipped to it and named here (ci95_low, ci95_high).
  std::optional<Range> range;
  std::vector<std::string> clipped;
};

// t quantile of 0.975 with `df` degrees of freedom (df ≥ 1).
double StudentT975(int df);

// Groups in order of their first point; metrics in the sweep file's order.
// `configs`: every point's config as run, in point order, for the declared
// ranges the intervals are clipped to (none: nothing clipped).
std::vector<Statistic> Aggregate(const SweepFile& file, const std::vector<Json>& rows,
                                 const std::vector<Json>& configs = {});

// summary.csv: the group columns, metric, n, mean, median, std, ci95_low, ci95_high, interval.
std::string SummaryCsv(const SweepFile& file, const std::vector<Statistic>& stats);
std::vector<std::string> SummaryColumns(const SweepFile& file);
std::vector<std::string> SummaryCells(const SweepFile& file, const Statistic& s);
// The `interval` cell: the method and n, and the range when an end was clipped.
std::string IntervalText(const Statistic& s);
// One message per group and metric whose n ≥ 2 values are all equal (a zero-width interval).
std::vector<std::string> ZeroWidthWarnings(const std::vector<Statistic>& stats);

// A number as the tables write it (6 significant digits), "" for none.
std::string Shortest(double v);
std::string Opt(const std::optional<double>& v);
// Rows of cells as columns aligned by spaces, one line each.
std::string AlignedTable(const std::vector<std::vector<std::string>>& lines);
// The same as an aligned text table for the terminal.
std::string SummaryTable(const SweepFile& file, const std::vector<Statistic>& stats);
Json StatisticsJson(const std::vector<Statistic>& stats);

}  // namespace gig::sweep
