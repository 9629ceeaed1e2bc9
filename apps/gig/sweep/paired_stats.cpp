#include "paired_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "point_run.h"
#include "sweep_pairing.h"
#include "sweep_table.h"

namespace gig::sweep {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const Axis& CompareAxis(const SweepFile& file) {
  for (const auto& a : file.axes)
    if (a.name == file.pairing.axis) return a;
  throw std::logic_error("the compare axis is not an axis");
}

std::string SidesText(const PairedStatistic& s) {
  return s.name_a + " − " + s.name_b;
}

std::string Where(const PairedStatistic& s) {
  return SidesText(s) + (s.group.empty() ? "" : ", group " + s.group.dump()) + ", " + s.metric;
}

// The paired statistic's own warnings, as summary.csv's `warning` cell and sweep.json write them.
std::vector<std::string> OwnWarnings(const SweepFile& file, const PairedStatistic& s) {
  std::vector<std::string> out;
  if (s.n >= 2 && s.stddev && *s.stddev == 0)
    out.push_back("all " + std::to_string(s.n) + " differences are " + Shortest(*s.mean) +
                  ", so the intervals have zero width");
  if (!s.incomplete.empty()) {
    std::string keys;
    for (std::size_t i = 0; i < s.incomplete.size() && i < 5; ++i) keys += (i ? ", " : "") + ValueText(s.incomplete[i]);
    if (s.incomplete.size() > 5) keys += ", ...";
    out.push_back(std::to_string(s.incomplete.size()) + " pair(s) left out (" + file.pairing.pair_by + " " + keys +
                  "): a side did not finish or did not record the metric");
  }
  return out;
}

std::string Joined(const std::vector<std::string>& parts, const std::string& by) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : by) + p;
  return out;
}

// Clips [low, high] of `name` to the range, recording the ends it moved.
void Clip(std::optional<double>& low, std::optional<double>& high, const Range& range, const std::string& name,
          std::vector<std::string>& clipped) {
  if (low && *low < range.low) {
    low = range.low;
    clipped.push_back(name + "_low");
  }
  if (high && *high > range.high) {
    high = range.high;
    clipped.push_back(name + "_high");
  }
}

}  // namespace

bool HigherIsBetter(const std::string& metric) { return metric == "value" || metric == "follower_value"; }

std::vector<PairedStatistic> AggregatePaired(const SweepPlan& plan, const std::vector<Json>& rows,
                                             const std::vector<Json>& configs) {
  const SweepFile& file = plan.file;
  std::vector<PairedStatistic> out;
  if (!file.pairing.enabled()) return out;
  const Axis& axis = CompareAxis(file);
  for (std::size_t ci = 0; ci < file.pairing.comparisons.size(); ++ci) {
    const Comparison& c = file.pairing.comparisons[ci];
    for (const MatchedGroup& group : MatchPairs(plan, c)) {
      for (const auto& metric : file.metrics) {
        PairedStatistic s;
        s.comparison = ci;
        s.side_a = ToJson(axis.values[c.a]);
        s.side_b = ToJson(axis.values[c.b]);
        s.name_a = SideName(file, c.a);
        s.name_b = SideName(file, c.b);
        s.group = group.group;
        s.metric = metric;
        std::vector<double> d;
        bool bounded = configs.size() == rows.size();
        Range range{kInf, -kInf};
        for (const MatchedPair& pair : group.pairs) {
          const bool both = pair.a < rows.size() && pair.b < rows.size();
          const Json* a = both ? &rows[pair.a] : nullptr;
          const Json* b = both ? &rows[pair.b] : nullptr;
          if (!both || !IsFinished(a->value("status", "")) || !IsFinished(b->value("status", "")) ||
              !(*a)[metric].is_number() || !(*b)[metric].is_number()) {
            s.incomplete.push_back(pair.key);
            continue;
          }
          const double x = (*a)[metric].get<double>() - (*b)[metric].get<double>();
          d.push_back(x);
          if (x == 0) ++s.ties;
          else if ((x > 0) == HigherIsBetter(metric)) ++s.a_better;
          else ++s.b_better;
          if (bounded) {
            const Range ra = MetricRange(metric, configs[pair.a]), rb = MetricRange(metric, configs[pair.b]);
            const double low = ra.low - rb.high, high = ra.high - rb.low;
            if (!std::isfinite(low) || !std::isfinite(high)) bounded = false;
            range = {std::min(range.low, low), std::max(range.high, high)};
          }
        }
        s.n = d.size();
        if (!d.empty()) {
          double sum = 0;
          for (double x : d) sum += x;
          const double n = static_cast<double>(d.size());
          s.mean = sum / n;
          s.median = Median(d);
          s.wilcoxon = WilcoxonSignedRank(d);
          const Interval boot = BootstrapMedianInterval(d, file.pairing.resamples, file.pairing.seed);
          s.median_low = boot.low;
          s.median_high = boot.high;
          if (d.size() >= 2) {
            double ss = 0;
            for (double x : d) ss += (x - *s.mean) * (x - *s.mean);
            s.stddev = std::sqrt(ss / (n - 1));
            const double half = StudentT975(static_cast<int>(d.size()) - 1) * *s.stddev / std::sqrt(n);
            s.low = *s.mean - half;
            s.high = *s.mean + half;
          }
          if (bounded) {
            s.range = range;
            Clip(s.low, s.high, range, "ci95", s.clipped);
            Clip(s.median_low, s.median_high, range, "median_ci95", s.clipped);
          }
        }
        out.push_back(std::move(s));
      }
    }
  }
  return out;
}

std::vector<std::string> PairedWarnings(const SweepFile& file, const std::vector<PairedStatistic>& paired) {
  std::vector<std::string> out;
  for (const auto& s : paired)
    for (const auto& w : OwnWarnings(file, s)) out.push_back(Where(s) + ": " + w);
  return out;
}

const std::vector<std::string>& PairedColumns() {
  static const std::vector<std::string> kColumns{
      "side_a",   "side_b",     "better",    "a_better",        "b_better",         "ties",
      "incomplete", "wilcoxon_w", "wilcoxon_p", "wilcoxon",      "median_ci95_low", "median_ci95_high",
      "median_interval", "clipped", "warning"};
  return kColumns;
}

std::string PairedSummaryCsv(const SweepFile& file, const std::vector<Statistic>& stats,
                             const std::vector<PairedStatistic>& paired) {
  std::vector<std::string> header = SummaryColumns(file);
  for (const auto& c : PairedColumns()) header.push_back(c);
  std::string out = CsvLine(header);
  for (const auto& s : stats) {
    std::vector<std::string> cells = SummaryCells(file, s);
    cells.resize(header.size() - 1);
    cells[header.size() - 2] = Joined(s.clipped, " ");  // the `clipped` column
    const auto warning = ZeroWidthWarnings({s});
    cells.push_back(warning.empty() ? "" : warning.front());
    out += CsvLine(cells);
  }
  const std::vector<std::string> strata = PairingStrata(file);
  const std::string boot = "bootstrap percentile 95%, " + std::to_string(file.pairing.resamples) + " resamples, seed " +
                           std::to_string(file.pairing.seed);
  for (const auto& s : paired) {
    std::vector<std::string> cells;
    for (const auto& axis : file.group_by) {
      const bool stratum = std::find(strata.begin(), strata.end(), axis) != strata.end();
      cells.push_back(stratum ? CellText(s.group[axis]) : "");
      if (HasLabels(file, axis)) cells.push_back(stratum ? LabelOf(file, axis, s.group[axis]) : "");
    }
    cells.push_back(s.metric);
    cells.push_back(std::to_string(s.n));
    for (const auto& v : {s.mean, s.median, s.stddev, s.low, s.high}) cells.push_back(Opt(v));
    cells.push_back(s.low ? std::string(kPairedIntervalMethod) + ", n=" + std::to_string(s.n) : "");
    // With compare.names the sides are their names; else their values as the group cells write them.
    const bool named = !file.pairing.names.empty();
    cells.push_back(named ? s.name_a : CellText(s.side_a));
    cells.push_back(named ? s.name_b : CellText(s.side_b));
    cells.push_back(HigherIsBetter(s.metric) ? "higher" : "lower");
    for (std::size_t k : {s.a_better, s.b_better, s.ties, s.incomplete.size()}) cells.push_back(std::to_string(k));
    const bool tested = s.wilcoxon.p.has_value();
    cells.push_back(tested ? Shortest(s.wilcoxon.w_plus) : "");
    cells.push_back(Opt(s.wilcoxon.p));
    cells.push_back(s.n > 0 ? s.wilcoxon.method + ", n=" + std::to_string(s.wilcoxon.n) : "");
    cells.push_back(Opt(s.median_low));
    cells.push_back(Opt(s.median_high));
    cells.push_back(s.median_low ? boot : "");
    cells.push_back(Joined(s.clipped, " "));
    cells.push_back(Joined(OwnWarnings(file, s), "; "));
    out += CsvLine(cells);
  }
  return out;
}

std::string PairedTable(const SweepFile& file, const std::vector<PairedStatistic>& paired) {
  const std::vector<std::string> strata = PairingStrata(file);
  std::string out;
  for (std::size_t ci = 0; ci < file.pairing.comparisons.size(); ++ci) {
    std::vector<std::vector<std::string>> lines;
    std::vector<std::string> header = strata;
    for (const char* c : {"metric", "pairs", "mean a-b", "95% (paired t)", "median a-b", "95% (bootstrap)",
                          "better a/b/tie", "Wilcoxon p"})
      header.push_back(c);
    lines.push_back(header);
    const PairedStatistic* first = nullptr;
    for (const auto& s : paired) {
      if (s.comparison != ci) continue;
      if (!first) first = &s;
      std::vector<std::string> cells;
      for (const auto& axis : strata) cells.push_back(ShortValueText(file, axis, s.group[axis]));
      cells.push_back(s.metric);
      cells.push_back(std::to_string(s.n) + (s.incomplete.empty() ? "" : " (+" + std::to_string(s.incomplete.size()) + " left out)"));
      auto interval = [&](const std::optional<double>& low, const std::optional<double>& high, const std::string& name) {
        if (!low) return std::string("-");
        bool clipped = false;
        for (const auto& c : s.clipped) clipped = clipped || c == name + "low" || c == name + "high";
        return "[" + Shortest(*low) + ", " + Shortest(*high) + "]" + (clipped ? " clipped" : "");
      };
      cells.push_back(s.mean ? Shortest(*s.mean) : "-");
      cells.push_back(interval(s.low, s.high, "ci95_"));
      cells.push_back(s.median ? Shortest(*s.median) : "-");
      cells.push_back(interval(s.median_low, s.median_high, "median_ci95_"));
      cells.push_back(std::to_string(s.a_better) + "/" + std::to_string(s.b_better) + "/" + std::to_string(s.ties));
      cells.push_back(s.wilcoxon.p ? Shortest(*s.wilcoxon.p) + (s.wilcoxon.method.rfind("exact", 0) == 0 ? "" : " (normal)")
                                   : "-");
      lines.push_back(cells);
    }
    if (!first) continue;
    out += "\npaired by " + file.pairing.pair_by + ": a = " + first->name_a + ", b = " + first->name_b + " (" +
           file.pairing.axis + "), differences a - b\n";
    out += AlignedTable(lines);
  }
  return out;
}

Json PairedStatisticsJson(const std::vector<PairedStatistic>& paired) {
  auto opt = [](const std::optional<double>& v) { return v ? Json(*v) : Json(); };
  Json out = Json::array();
  for (const auto& s : paired) {
    Json j = Json::object();
    j["comparison"] = {{"a", s.side_a}, {"b", s.side_b}, {"names", {s.name_a, s.name_b}}};
    j["group"] = s.group;
    j["metric"] = s.metric;
    j["better"] = HigherIsBetter(s.metric) ? "higher" : "lower";
    j["pairs"] = s.n;
    j["incomplete"] = s.incomplete;
    j["mean"] = opt(s.mean);
    j["median"] = opt(s.median);
    j["std"] = opt(s.stddev);
    j["ci95_low"] = opt(s.low);
    j["ci95_high"] = opt(s.high);
    j["median_ci95_low"] = opt(s.median_low);
    j["median_ci95_high"] = opt(s.median_high);
    j["range"] = s.range ? Json::array({s.range->low, s.range->high}) : Json();
    j["clipped"] = s.clipped;
    j["a_better"] = s.a_better;
    j["b_better"] = s.b_better;
    j["ties"] = s.ties;
    j["wilcoxon"] = {{"n", s.wilcoxon.n},
                     {"w_plus", s.n > 0 ? Json(s.wilcoxon.w_plus) : Json()},
                     {"p", opt(s.wilcoxon.p)},
                     {"method", s.n > 0 ? Json(s.wilcoxon.method) : Json()}};
    out.push_back(std::move(j));
  }
  return out;
}

Json PairingJson(const SweepFile& file) {
  const Pairing& p = file.pairing;
  const Axis& axis = CompareAxis(file);
  Json comparisons = Json::array();
  for (const auto& c : p.comparisons)
    comparisons.push_back({{"a", ToJson(axis.values[c.a])},
                           {"b", ToJson(axis.values[c.b])},
                           {"names", {SideName(file, c.a), SideName(file, c.b)}},
                           {"where", c.where}});
  return {{"pair_by", p.pair_by},
          {"axis", p.axis},
          {"group_by", PairingStrata(file)},
          {"comparisons", comparisons},
          {"difference", "a - b"},
          {"interval_method", std::string(kPairedIntervalMethod) +
                                  ": mean(d) ± t(0.975, n-1)·s_d/√n; none for n < 2; clipped to the range of d"},
          {"median_interval_method",
           "percentile bootstrap 95% of the median of d: " + std::to_string(p.resamples) +
               " resamples with replacement, mt19937_64 seeded " + std::to_string(p.seed) +
               ", order statistics ⌈0.025·B⌉ and ⌈0.975·B⌉; clipped to the range of d"},
          {"wilcoxon_method", "two-sided signed-rank test of median(d) = 0, zero differences dropped; exact for n ≤ " +
                                  std::to_string(kWilcoxonExactMax) +
                                  " (every sign assignment of the mid-ranks), else the normal approximation with "
                                  "tie and continuity corrections"},
          {"resamples", p.resamples},
          {"seed", p.seed}};
}

}  // namespace gig::sweep
