#include "sweep_stats.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "point_run.h"
#include "sweep_table.h"

namespace gig::sweep {

std::string Shortest(double v) {
  char buffer[64];
  auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 6);
  return std::string(buffer, r.ptr);
}

std::string Opt(const std::optional<double>& v) { return v ? Shortest(*v) : ""; }

// An open end of a metric's range.
constexpr double kOpenEnd = std::numeric_limits<double>::infinity();

Range MetricRange(const std::string& metric, const Json& config) {
  if (metric == "steps") {
    double most = kOpenEnd;
    if (config.is_object() && config.contains("game") && config["game"].is_object() &&
        config["game"].contains("schedule") && config["game"]["schedule"].is_object() &&
        config["game"]["schedule"].contains("max_steps") && config["game"]["schedule"]["max_steps"].is_number())
      most = config["game"]["schedule"]["max_steps"].get<double>();
    return {0, most};
  }
  if (metric == "solves" || metric == "solver_failures" || metric == "wall_seconds" || metric == "epsilon")
    return {0, kOpenEnd};
  return {-kOpenEnd, kOpenEnd};
}


std::string AlignedTable(const std::vector<std::vector<std::string>>& lines) {
  std::vector<std::size_t> width;
  for (const auto& l : lines) {
    if (width.size() < l.size()) width.resize(l.size(), 0);
    for (std::size_t c = 0; c < l.size(); ++c) width[c] = std::max(width[c], l[c].size());
  }
  std::string out;
  for (const auto& l : lines) {
    for (std::size_t c = 0; c < l.size(); ++c)
      out += l[c] + (c + 1 < l.size() ? std::string(width[c] - l[c].size() + 2, ' ') : "");
    out += "\n";
  }
  return out;
}

double StudentT975(int df) {
  const boost::math::students_t_distribution<double> t(df);
  return boost::math::quantile(boost::math::complement(t, 0.025));
}

std::vector<Statistic> Aggregate(const SweepFile& file, const std::vector<Json>& rows,
                                 const std::vector<Json>& configs) {
  std::vector<Json> groups;
  std::map<std::string, std::size_t> group_of;
  std::vector<std::vector<const Json*>> members;
  const bool ranged = !configs.empty() && configs.size() == rows.size();
  for (const Json& row : rows) {
    Json g = Json::object();
    for (const auto& axis : file.group_by) g[axis] = row["axes"][axis];
    const auto [it, fresh] = group_of.emplace(g.dump(), groups.size());
    if (fresh) {
      groups.push_back(g);
      members.emplace_back();
    }
    if (IsFinished(row.value("status", ""))) members[it->second].push_back(&row);
  }
  std::vector<Statistic> out;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const auto& metric : file.metrics) {
      Statistic s;
      s.group = groups[g];
      s.metric = metric;
      std::vector<double> xs;
      for (const Json* row : members[g])
        if ((*row)[metric].is_number()) xs.push_back((*row)[metric].get<double>());
      s.n = xs.size();
      if (!xs.empty()) {
        double sum = 0;
        for (double x : xs) sum += x;
        const double mean = sum / static_cast<double>(xs.size());
        s.mean = mean;
        std::sort(xs.begin(), xs.end());
        const std::size_t h = xs.size() / 2;
        s.median = xs.size() % 2 ? xs[h] : (xs[h - 1] + xs[h]) / 2;
        if (xs.size() >= 2) {
          double ss = 0;
          for (double x : xs) ss += (x - mean) * (x - mean);
          const double sd = std::sqrt(ss / static_cast<double>(xs.size() - 1));
          const double half = StudentT975(static_cast<int>(xs.size()) - 1) * sd / std::sqrt(static_cast<double>(xs.size()));
          s.stddev = sd;
          s.low = mean - half;
          s.high = mean + half;
        }
      }
      if (ranged && s.low) {
        // The group's values, hence their mean, lie within its points' ranges.
        Range range{kOpenEnd, -kOpenEnd};
        for (const Json* row : members[g]) {
          if (!(*row)[metric].is_number()) continue;
          const Range r = MetricRange(metric, configs[static_cast<std::size_t>(row - rows.data())]);
          range = {std::min(range.low, r.low), std::max(range.high, r.high)};
        }
        if (std::isfinite(range.low) && *s.low < range.low) {
          s.low = range.low;
          s.clipped.push_back("ci95_low");
        }
        if (std::isfinite(range.high) && *s.high > range.high) {
          s.high = range.high;
          s.clipped.push_back("ci95_high");
        }
        if (!s.clipped.empty()) s.range = range;
      }
      out.push_back(std::move(s));
    }
  }
  return out;
}

std::vector<std::string> SummaryColumns(const SweepFile& file) {
  std::vector<std::string> header;
  for (const auto& axis : file.group_by) {
    header.push_back(axis);
    if (HasLabels(file, axis)) header.push_back(axis + " label");
  }
  for (const char* c : {"metric", "n", "mean", "median", "std", "ci95_low", "ci95_high", "interval"}) header.push_back(c);
  return header;
}

std::vector<std::string> SummaryCells(const SweepFile& file, const Statistic& s) {
  std::vector<std::string> cells;
  for (const auto& axis : file.group_by) {
    cells.push_back(CellText(s.group[axis]));
    if (HasLabels(file, axis)) cells.push_back(LabelOf(file, axis, s.group[axis]));
  }
  cells.push_back(s.metric);
  cells.push_back(std::to_string(s.n));
  for (const auto& v : {s.mean, s.median, s.stddev, s.low, s.high}) cells.push_back(Opt(v));
  cells.push_back(IntervalText(s));
  return cells;
}

std::string IntervalText(const Statistic& s) {
  // The method and its sample size, only where there is an interval.
  if (!s.low) return "";
  std::string text = std::string(kIntervalMethod) + ", n=" + std::to_string(s.n);
  if (s.range) {
    auto end = [](double v) { return std::isfinite(v) ? Shortest(v) : std::string(v > 0 ? "inf" : "-inf"); };
    text += ", clipped to the metric's range [" + end(s.range->low) + ", " + end(s.range->high) + "]";
  }
  return text;
}

std::string SummaryCsv(const SweepFile& file, const std::vector<Statistic>& stats) {
  std::string out = CsvLine(SummaryColumns(file));
  for (const auto& s : stats) out += CsvLine(SummaryCells(file, s));
  return out;
}

std::vector<std::string> ZeroWidthWarnings(const std::vector<Statistic>& stats) {
  std::vector<std::string> out;
  for (const auto& s : stats)
    if (s.n >= 2 && s.stddev && *s.stddev == 0)
      out.push_back((s.group.empty() ? std::string("all points") : "group " + s.group.dump()) + ", " + s.metric +
                    ": all " + std::to_string(s.n) + " values are " + Shortest(*s.mean) +
                    ", so the 95% interval has zero width (a metric that does not vary, or repeats of a "
                    "deterministic config)");
  return out;
}

std::string SummaryTable(const SweepFile& file, const std::vector<Statistic>& stats) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> header = file.group_by;
  for (const char* c : {"metric", "n", "mean", "median", "std", "95% interval (student-t)"}) header.push_back(c);
  lines.push_back(header);
  for (const auto& s : stats) {
    std::vector<std::string> cells;
    // A long value is never printed whole: its label, or its text cut short.
    for (const auto& axis : file.group_by) cells.push_back(ShortValueText(file, axis, s.group[axis]));
    cells.push_back(s.metric);
    cells.push_back(std::to_string(s.n));
    cells.push_back(s.mean ? Shortest(*s.mean) : "-");
    cells.push_back(s.median ? Shortest(*s.median) : "-");
    cells.push_back(s.stddev ? Shortest(*s.stddev) : "-");
    cells.push_back(s.low ? "[" + Shortest(*s.low) + ", " + Shortest(*s.high) + "]" + (s.clipped.empty() ? "" : " clipped")
                          : s.n == 1 ? "- (n=1)" : "-");
    lines.push_back(cells);
  }
  return AlignedTable(lines);
}

Json StatisticsJson(const std::vector<Statistic>& stats) {
  Json out = Json::array();
  auto opt = [](const std::optional<double>& v) { return v ? Json(*v) : Json(); };
  for (const auto& s : stats) {
    Json j = {{"group", s.group}, {"metric", s.metric}, {"n", s.n}, {"mean", opt(s.mean)},
              {"median", opt(s.median)}, {"std", opt(s.stddev)}, {"ci95_low", opt(s.low)}, {"ci95_high", opt(s.high)}};
    j["interval"] = s.low ? Json(std::string(kIntervalMethod)) : Json();
    // Only where an end was clipped, so that other sweeps' files are as before.
    if (s.range) {
      auto end = [](double v) { return std::isfinite(v) ? Json(v) : Json(); };
      j["range"] = Json::array({end(s.range->low), end(s.range->high)});
      j["clipped"] = s.clipped;
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace gig::sweep
