#include "sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "figure.h"
#include "report_html.h"
#include "gig/bounded_json.h"
#include "gig/file_kind.h"
#include "point_run.h"
#include "style.h"
#include "svg_text.h"
#include "sweep_figure_parts.h"
#include "sweep_stats.h"
#include "sweep_table.h"

namespace gig::plot {

namespace {

std::string ReadAtMost(const std::string& path, std::size_t limit, bool& too_large) {
  std::string text;
  try {
    text = ReadRegularFile(path, limit);  // a FIFO would block, a device never ends
  } catch (const InputFileError& e) {
    throw RunFileError(RunFileError::Kind::kUnreadable, path + ": cannot read the file: " + e.reason());
  }
  too_large = text.size() > limit;
  return text;
}

Json Parse(const std::string& path) {
  bool too_large = false;
  const std::string text = ReadAtMost(path, kMaxRunFileBytes, too_large);
  if (too_large) throw RunFileError(RunFileError::Kind::kMalformed, path + ": larger than 64 MiB");
  if (FindInvalidUtf8(text) != std::string::npos)
    throw RunFileError(RunFileError::Kind::kNotJson, path + ": not UTF-8 text");
  try {
    return ParseBoundedJson(text, kMaxRunJsonDepth);
  } catch (const JsonTooDeep&) {
    throw RunFileError(RunFileError::Kind::kMalformed, path + ": nested deeper than 64 levels");
  } catch (const std::exception& e) {
    throw RunFileError(RunFileError::Kind::kNotJson, path + ": not JSON: " + e.what());
  }
}

[[noreturn]] void Bad(const std::string& path, const std::string& key, const std::string& what) {
  throw RunFileError(RunFileError::Kind::kMalformed, path + ": " + key + ": " + what);
}

std::vector<std::string> Names(const SweepData& s, const Json& list, const std::string& key) {
  std::vector<std::string> out;
  if (!list.is_array()) Bad(s.path, key, "expected a list of names");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_string() || list[i].get<std::string>().empty() || list[i].get<std::string>().size() > 1000)
      Bad(s.path, key + "[" + std::to_string(i) + "]", "expected a name of 1 to 1000 bytes");
    out.push_back(list[i].get<std::string>());
  }
  return out;
}

sweep::SweepFile Grouping(const SweepData& s, std::vector<std::string> group_by) {
  sweep::SweepFile f;
  f.group_by = std::move(group_by);
  f.metrics = s.metrics;
  return f;
}

std::string Axis(const SweepData& s) {
  if (!s.plot_axis.empty()) return s.plot_axis;
  if (!s.group_by.empty()) return s.group_by.front();
  return s.axes.empty() ? "" : s.axes.front();
}

// The statuses gig sweep writes (point_run.h).
bool IsPointStatus(const std::string& s) {
  return sweep::IsFinished(s) || sweep::IsFailed(s) || s == "interrupted" || s == "pending";
}

// "3 points: 2 failed, 1 interrupted", in the order first seen.
std::string StatusCounts(const std::vector<Json>& rows) {
  std::vector<std::pair<std::string, int>> counts;
  for (const auto& r : rows) {
    const std::string status = r["status"].get<std::string>();
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == status; });
    if (it == counts.end())
      counts.emplace_back(status, 1);
    else
      ++it->second;
  }
  std::string out = std::to_string(rows.size()) + (rows.size() == 1 ? " point" : " points");
  for (std::size_t i = 0; i < counts.size(); ++i)
    out += (i == 0 ? ": " : ", ") + std::to_string(counts[i].second) + " " + counts[i].first;
  return out;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

bool IsSweepFile(const std::string& path) {
  try {
    const Json j = Parse(path);
    return j.is_object() && j.value("format", "") == "gig-sweep";
  } catch (const RunFileError&) {
    return false;
  }
}

SweepData LoadSweep(const std::string& path) {
  SweepData s;
  s.path = path;
  s.doc = Parse(path);
  if (!s.doc.is_object() || s.doc.value("format", "") != "gig-sweep")
    throw RunFileError(RunFileError::Kind::kNotGigResult, path + ": not a gig sweep (format: gig-sweep)");
  if (s.doc.value("sweep_format_version", 0) != sweep::kSweepFormatVersion)
    throw RunFileError(RunFileError::Kind::kOtherVersion, path + ": sweep_format_version " +
                                                              s.doc.value("sweep_format_version", Json()).dump() +
                                                              "; this gig reads version 1");
  const Json& axes = s.doc.value("axes", Json());
  if (!axes.is_array()) Bad(path, "axes", "expected a list");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (!axes[i].is_object() || !axes[i].contains("name") || !axes[i]["name"].is_string())
      Bad(path, "axes[" + std::to_string(i) + "]", "expected {name, ...}");
    s.axes.push_back(axes[i]["name"].get<std::string>());
  }
  s.group_by = Names(s, s.doc.value("group_by", Json()), "group_by");
  s.metrics = Names(s, s.doc.value("metrics", Json()), "metrics");
  for (const auto& m : s.metrics)
    if (std::find(sweep::RowMetrics().begin(), sweep::RowMetrics().end(), m) == sweep::RowMetrics().end())
      Bad(path, "metrics", "unknown metric '" + Shown(m) + "'");
  for (const auto& g : s.group_by)
    if (std::find(s.axes.begin(), s.axes.end(), g) == s.axes.end()) Bad(path, "group_by", "'" + Shown(g) + "' is no axis");
  const Json& points = s.doc.value("points", Json());
  if (!points.is_array()) Bad(path, "points", "expected a list");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = "points[" + std::to_string(i) + "]";
    const Json& p = points[i];
    if (!p.is_object() || !p.value("status", Json()).is_string() || !p.value("axes", Json()).is_object())
      Bad(path, key, "expected a row {status, axes, ...}");
    if (const std::string status = p["status"].get<std::string>(); !IsPointStatus(status))
      Bad(path, key + ".status",
          "expected converged, step-limit, solver-failures, aborted, failed, interrupted or pending, got '" +
              Shown(status) + "'");
    for (const auto& a : s.axes)
      if (!p["axes"].contains(a)) Bad(path, key + ".axes", "no value of axis '" + Shown(a) + "'");
    for (const auto& m : sweep::RowMetrics()) {
      const Json v = p.value(m, Json());
      if (!v.is_null() && (!v.is_number() || std::abs(v.get<double>()) > 1e12))
        Bad(path, key + "." + m, "expected null or a number of magnitude at most 1e12");
    }
  }
  return s;
}

void SelectInSweep(SweepData& s, const std::string& axis, const std::vector<std::string>& metrics) {
  const auto listed = [](const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + Shown(n);
    return out.empty() ? std::string("none") : out;
  };
  if (!axis.empty()) {
    if (std::find(s.axes.begin(), s.axes.end(), axis) == s.axes.end())
      throw SweepSelectionError("--axis: '" + Shown(axis) + "' is no axis of " + s.path +
                                " (its axes: " + listed(s.axes) + ")");
    s.plot_axis = axis;
  }
  if (metrics.empty()) return;
  for (const auto& m : metrics)
    if (std::find(s.metrics.begin(), s.metrics.end(), m) == s.metrics.end())
      throw SweepSelectionError("--metric: '" + Shown(m) + "' is not aggregated in " + s.path +
                                " (its metrics: " + listed(s.metrics) + ")");
  s.metrics = metrics;
}

namespace {

// The axis entry of sweep.json named `axis`, or null.
const Json* AxisEntryOf(const SweepData& s, const std::string& axis) {
  for (const auto& a : s.doc["axes"])
    if (a["name"] == axis) return &a;
  return nullptr;
}

// A set axis of two or more numbers is drawn as numbers; seeds, repeats and
// anything else as categories.
bool IsNumericAxis(const SweepData& s, const std::string& axis) {
  const Json* a = AxisEntryOf(s, axis);
  if (!a || a->value("kind", "") != "set") return false;
  const Json values = a->value("values", Json::array());
  if (!values.is_array() || values.size() < 2) return false;
  for (const auto& v : values)
    if (!v.is_number()) return false;
  return true;
}

void Widen(double& lo, double& hi, double v) { lo = std::min(lo, v), hi = std::max(hi, v); }

// The mean of `metric` per value of the axis with its Student-t interval,
// and every point: a line and band over a numeric axis, a point with its
// interval bar at each category otherwise (never joined: categories have no order to join).
std::optional<FigureScript> AxisFigure(const SweepData& s, const std::vector<Json>& rows, const std::string& axis,
                                       const std::vector<sweep::Statistic>& by_axis, const std::string& metric,
                                       const SweepLanguage& language) {
  // Numeric when the axis says so and every point agrees (sweep.json is untrusted).
  const bool numeric = !axis.empty() && IsNumericAxis(s, axis) &&
                       std::all_of(by_axis.begin(), by_axis.end(),
                                   [&](const sweep::Statistic& st) { return st.group[axis].is_number(); });
  FrameSpec frame;
  frame.ylabel = PlainText(MetricWords(metric, language));
  frame.x_log = true;  // when the values are positive and span two decades or more
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  std::vector<std::string> means, dots, band;
  std::vector<std::size_t> counts;
  std::map<std::string, double> position;
  bool any_mean = false;
  for (const auto& st : by_axis) {
    if (st.metric != metric) continue;
    const Json value = axis.empty() ? Json("all") : st.group[axis];
    const double x = numeric ? value.get<double>() : static_cast<double>(frame.categories.size());
    position[value.dump()] = x;
    if (numeric) frame.x_values.push_back(x);
    else frame.categories.push_back(PlainText(axis.empty() ? std::string("all points") : AxisValueText(s, axis, value)));
    counts.push_back(st.n);
    if (!st.mean) continue;
    any_mean = true;
    Widen(lo, hi, *st.mean);
    if (st.low) Widen(lo, hi, *st.low), Widen(lo, hi, *st.high);
    if (numeric) {
      means.push_back(Coordinate(x) + " " + Coordinate(*st.mean));
      if (st.low) band.push_back(Coordinate(x) + " " + Coordinate(*st.low) + " " + Coordinate(*st.high));
    } else {
      means.push_back(Coordinate(x) + " " + Coordinate(*st.mean) + " " + Coordinate(st.low ? *st.low : *st.mean) + " " +
                      Coordinate(st.high ? *st.high : *st.mean));
    }
  }
  if (!any_mean) return std::nullopt;  // no finished point has this metric
  std::map<double, int> seen;
  for (const auto& r : rows)
    if (HasValue(r, metric)) {
      const double x = position[(axis.empty() ? Json("all") : r["axes"][axis]).dump()];
      const double v = r[metric].get<double>();
      Widen(lo, hi, v);
      dots.push_back(Coordinate(numeric ? x : x + Jitter(seen[x]++)) + " " + Coordinate(v));
    }
  frame.ymin = lo, frame.ymax = hi;
  const std::string lead = DropCommonLead(frame.categories);
  frame.xlabel = PlainText(axis.empty() ? std::string("all points") : axis) + (lead.empty() ? "" : ": " + lead + " …") +
                 " · " + CountText(counts, "value");
  ScriptBuilder b;
  std::string data;
  if (numeric && band.size() >= 2) {
    data += b.Block("band", band);
    b.Element("$band using 1:2:3 with filledcurves fs transparent solid 0.25 noborder lc rgb '#0072b2' "
              "title '95 % interval'",
              "interval band");
    frame.key.push_back("95 % interval");
  }
  data += b.Block("points", dots);
  b.Element("$points using 1:2 with points pt 7 ps 0.7*psc lc rgb '#7f7f7f' title 'each point'", "points");
  frame.key.push_back("each point");
  data += b.Block("means", means);
  if (numeric) {
    b.Element("$means using 1:2 with linespoints lw 2 pt 7 ps 1.1*psc lc rgb '#0072b2' title 'mean'", "mean");
    frame.key.push_back("mean");
  } else {
    b.Element("$means using 1:2:3:4 with yerrorbars lw 2 pt 7 ps 1.1*psc lc rgb '#0072b2' title 'mean, 95 % interval'",
              "mean and interval");
    frame.key.push_back("mean, 95 % interval");
  }
  return FramedFigure(FileStem(metric) + "-vs-axis",
                      MetricWords(metric, language) + " against " + (axis.empty() ? std::string("the points") : axis) +
                          ": mean and 95 % Student-t interval, n = " + CountText(counts, "value").substr(4),
                      frame, data, b);
}

// Every finished point's value per group, with the group's median.
std::optional<FigureScript> GroupFigure(const SweepData& s, const std::vector<Json>& rows,
                                        const std::vector<sweep::Statistic>& by_group, const std::string& metric,
                                        const SweepLanguage& language) {
  FrameSpec frame;
  frame.ylabel = PlainText(MetricWords(metric, language));
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  std::map<std::string, int> position;
  std::vector<std::string> medians, dots;
  std::vector<std::size_t> counts;
  for (const auto& st : by_group) {
    if (st.metric != metric) continue;
    const int x = static_cast<int>(frame.categories.size());
    position[st.group.dump()] = x;
    frame.categories.push_back(PlainText(GroupValuesText(s, st.group)));
    counts.push_back(st.n);
    if (st.median) medians.push_back(std::to_string(x) + " " + Coordinate(*st.median) + " 0.3");
  }
  std::map<int, int> seen;
  for (const auto& r : rows) {
    if (!HasValue(r, metric)) continue;
    Json g = Json::object();
    for (const auto& a : s.group_by) g[a] = r["axes"][a];
    const int at = position[g.dump()];
    const double v = r[metric].get<double>();
    Widen(lo, hi, v);
    dots.push_back(Coordinate(at + Jitter(seen[at]++)) + " " + Coordinate(v));
  }
  if (dots.empty()) return std::nullopt;
  frame.ymin = lo, frame.ymax = hi;
  std::string groups;
  for (const auto& g : s.group_by) groups += (groups.empty() ? "" : ", ") + g;
  const std::string lead = DropCommonLead(frame.categories);
  frame.xlabel = PlainText(groups.empty() ? std::string("all points") : groups) + (lead.empty() ? "" : ": " + lead + " …") +
                 " · " + CountText(counts, "group");
  frame.key = {"each point", "median"};
  ScriptBuilder b;
  std::string data = b.Block("dots", dots);
  b.Element("$dots using 1:2 with points pt 7 ps 0.9*psc lc rgb '#0072b2' title 'each point'", "points");
  data += b.Block("medians", medians);
  b.Element("$medians using 1:2:3 with xerrorbars pt 0 lw 2 lc rgb '#d55e00' title 'median'", "median");
  return FramedFigure(FileStem(metric) + "-per-group",
                      MetricWords(metric, language) + " per group: every finished point, and the median", frame, data, b);
}

}  // namespace

static std::string Lowercase(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool HasValue(const Json& row, const std::string& metric) {
  return sweep::IsFinished(row["status"].get<std::string>()) && row.value(metric, Json()).is_number();
}

double Jitter(int k) { return 0.3 * (static_cast<double>((k * 37) % 21) / 20.0 - 0.5); }

std::string CountText(const std::vector<std::size_t>& counts, const std::string& per) {
  if (counts.empty()) return "n = 0";
  const auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
  const std::string n = *lo == *hi ? std::to_string(*lo) : std::to_string(*lo) + " to " + std::to_string(*hi);
  if (per == "pair") return "n = " + n + (*hi == 1 ? " pair" : " pairs") + (counts.size() > 1 ? " per comparison" : "");
  return "n = " + n + (counts.size() > 1 ? " per " + per : "");
}

FigureScript FramedFigure(const std::string& name, const std::string& title, const FrameSpec& frame,
                          const std::string& data, const ScriptBuilder& builder) {
  FigureScript fig;
  fig.name = name;
  fig.title = title;
  fig.data = data;
  fig.body = CommonSettings() + FrameCommands(LayOutFrame(frame), frame) + builder.Command("plot");
  fig.labels = builder.labels();
  fig.pdf = true;
  return fig;
}

std::vector<FigureScript> SweepFigures(const SweepData& s, const FigureOptions&) {
  std::vector<Json> rows(s.doc["points"].begin(), s.doc["points"].end());
  const std::string axis = Axis(s);
  const auto by_axis = sweep::Aggregate(Grouping(s, axis.empty() ? std::vector<std::string>{} : std::vector<std::string>{axis}), rows);
  const auto by_group = sweep::Aggregate(Grouping(s, s.group_by), rows);
  // gnuplot given nothing but NaN fails with a message of its own: say it here.
  const bool any_value = std::any_of(rows.begin(), rows.end(), [&](const Json& r) {
    return std::any_of(s.metrics.begin(), s.metrics.end(), [&](const std::string& m) { return HasValue(r, m); });
  });
  if (!any_value)
    throw NothingToPlotError("nothing to plot: no point of " + s.path + " finished with a value of " +
                             (s.metrics.empty() ? std::string("any metric (it aggregates none)") : Joined(s.metrics)) +
                             " (" + StatusCounts(rows) + ")");
  const SweepLanguage language = ReadSweepLanguage(s);
  std::vector<FigureScript> out;
  for (const auto& metric : s.metrics) {
    if (auto f = AxisFigure(s, rows, axis, by_axis, metric, language)) out.push_back(std::move(*f));
    if (auto f = GroupFigure(s, rows, by_group, metric, language)) out.push_back(std::move(*f));
  }
  if (out.empty())
    throw NothingToPlotError("nothing to plot: no finished point of " + s.path + " recorded a metric (" +
                             StatusCounts(rows) + ")");
  for (auto& f : PairedFigures(s, rows, language)) out.push_back(std::move(f));
  // Two comparisons may share names (or stems, or differ in case only): later ones get -2, -3, ...
  std::set<std::string> taken;
  for (auto& f : out) {
    const std::string stem = f.name;
    for (int n = 2; !taken.insert(Lowercase(f.name)).second; ++n) f.name = stem + "-" + std::to_string(n);
  }
  return out;
}

namespace {

std::string Cell(const std::string& text) { return "<td>" + XmlEscape(text) + "</td>"; }

std::string OptNum(const Json& j, const char* key) {
  const Json v = j.value(key, Json());
  return v.is_number() ? Num(v.get<double>()) : std::string("–");
}

std::string Interval(const Json& j, const char* low, const char* high) {
  const Json l = j.value(low, Json()), h = j.value(high, Json());
  return l.is_number() && h.is_number() ? "[" + Num(l.get<double>()) + ", " + Num(h.get<double>()) + "]" : "–";
}

// sweep.json's paired_statistics as a table: per comparison, stratum and
// metric, the differences a − b and how often each side is better.
std::string PairedTable(const SweepData& s, const SweepLanguage& language) {
  const Json pairing = s.doc.value("pairing", Json());
  const Json paired = s.doc.value("paired_statistics", Json());
  if (!pairing.is_object() || !paired.is_array()) return "";
  std::string h = "<h2>Paired comparisons</h2>\n<p>Paired by " + XmlEscape(pairing.value("pair_by", "")) +
                  ": the differences a − b of each pair (" + XmlEscape(pairing.value("axis", "")) +
                  "), their mean with the paired Student-t 95 % interval, their median with a bootstrap 95 % "
                  "interval, the two-sided Wilcoxon signed-rank p-value, and how many pairs each side does better "
                  "on.</p>\n<table id=\"paired\">\n<tr><th>a − b</th><th>group</th><th>metric</th><th>pairs</th>"
                  "<th>mean difference</th><th>95 % interval (t)</th><th>median difference</th>"
                  "<th>95 % interval (bootstrap)</th><th>Wilcoxon p</th><th>a better</th><th>b better</th>"
                  "<th>ties</th><th>notes</th></tr>\n";
  for (const auto& st : paired) {
    if (!st.is_object()) continue;
    const Json cmp = st.value("comparison", Json::object());
    const Json names = cmp.value("names", Json::array());
    const auto name = [&](std::size_t i, const char* side) {
      return names.is_array() && names.size() == 2 && names[i].is_string() ? names[i].get<std::string>()
                                                                             : ShortValueText(cmp.value(side, Json()));
    };
    const Json w = st.value("wilcoxon", Json::object());
    const std::string metric = st.value("metric", "");
    std::string notes;
    const Json clipped = st.value("clipped", Json::array());
    if (clipped.is_array() && !clipped.empty()) {
      std::string ends;
      for (const auto& c : clipped) ends += (ends.empty() ? "" : ", ") + ShortValueText(c);
      notes += "clipped to the range of d: " + ends;
    }
    const Json incomplete = st.value("incomplete", Json::array());
    if (incomplete.is_array() && !incomplete.empty())
      notes += std::string(notes.empty() ? "" : "; ") + std::to_string(incomplete.size()) + " incomplete pair" +
               (incomplete.size() == 1 ? "" : "s") + " left out";
    const Json group = st.value("group", Json::object());
    h += "<tr>" + Cell(name(0, "a") + " − " + name(1, "b")) +
         Cell(group.is_object() ? GroupText(s, group) : std::string("all points")) +
         Cell(MetricWords(metric, language) + " (" + metric + ")") + Cell(OptNum(st, "pairs")) + Cell(OptNum(st, "mean")) +
         Cell(Interval(st, "ci95_low", "ci95_high")) + Cell(OptNum(st, "median")) +
         Cell(Interval(st, "median_ci95_low", "median_ci95_high")) +
         Cell(OptNum(w, "p") + (w.value("method", Json()).is_string() ? " (" + w["method"].get<std::string>() + ")" : "")) +
         Cell(OptNum(st, "a_better")) + Cell(OptNum(st, "b_better")) + Cell(OptNum(st, "ties")) + Cell(notes) + "</tr>\n";
  }
  return h + "</table>\n";
}

}  // namespace

std::string SweepReportHtml(const SweepData& s, const std::vector<DrawnFigure>& figures, const std::string& folder) {
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream t;
    t << in.rdbuf();
    return t.str();
  };
  const SweepLanguage language = ReadSweepLanguage(s);
  std::vector<Json> rows(s.doc["points"].begin(), s.doc["points"].end());
  const auto stats = sweep::Aggregate(Grouping(s, s.group_by), rows);
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>gig sweep " +
                  XmlEscape(s.path) +
                  "</title>\n<style>\nbody{font-family:'DejaVu Sans',sans-serif;max-width:1100px;margin:auto}"
                  "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}\n"
                  "figure svg{max-width:100%;height:auto;display:block}\n"
                  "</style>\n</head>\n<body>\n<h1>gig sweep</h1>\n<p>" +
                  XmlEscape(s.path) + "</p>\n";
  const Json counts = s.doc.value("counts", Json::object());
  h += "<h2>Points</h2>\n<table>\n";
  for (const char* k : {"points", "finished", "failed", "solver_failures", "pending"})
    h += "<tr><th>" + std::string(k) + "</th><td>" + XmlEscape(counts.value(k, Json()).dump()) + "</td></tr>\n";
  // Each value as the figures name it; a long list is cut (a sweep may have thousands of seeds).
  h += "</table>\n<h2>Axes</h2>\n<table>\n<tr><th>axis</th><th>values</th></tr>\n";
  for (const auto& a : s.doc["axes"]) {
    std::string values;
    const Json list = a.value("values", Json::array());
    for (std::size_t i = 0; i < list.size() && i < 50; ++i)
      values += (values.empty() ? "" : ", ") + AxisValueText(s, a["name"].get<std::string>(), list[i]);
    if (list.size() > 50) values += ", … (" + std::to_string(list.size()) + " values)";
    h += "<tr><td>" + XmlEscape(a["name"].get<std::string>()) + "</td><td>" + XmlEscape(values) + "</td></tr>\n";
  }
  h += "</table>\n<h2>Statistics</h2>\n<p>Over the finished points of each group: mean, median, sample standard "
       "deviation and the 95 % Student-t interval of the mean (none for n &lt; 2).</p>\n<table>\n<tr><th>group</th>"
       "<th>metric</th><th>n</th><th>mean</th><th>median</th><th>std</th><th>95 % interval</th></tr>\n";
  auto opt = [](const std::optional<double>& v) { return v ? Num(*v) : std::string("–"); };
  for (const auto& st : stats)
    h += "<tr><td>" + XmlEscape(GroupText(s, st.group)) + "</td><td>" +
         XmlEscape(MetricWords(st.metric, language) + " (" + st.metric + ")") + "</td><td>" + std::to_string(st.n) +
         "</td><td>" + opt(st.mean) + "</td><td>" + opt(st.median) + "</td><td>" + opt(st.stddev) + "</td><td>" +
         (st.low ? "[" + Num(*st.low) + ", " + Num(*st.high) + "] (Student t, n=" + std::to_string(st.n) + ")" : "–") +
         "</td></tr>\n";
  h += "</table>\n" + PairedTable(s, language) + "<h2>Figures</h2>\n";
  int index = 0;
  for (const auto& f : figures) {
    h += "<figure class=\"gig-figure\" id=\"figure-" + XmlEscape(f.name) + "\">\n";
    for (const auto& file : f.files)
      if (std::filesystem::path(file).extension() == ".svg")
        h += InlineSvg(read(std::filesystem::path(folder) / file), "f" + std::to_string(index) + "-") + "\n";
    h += "<figcaption>" + XmlEscape(f.title) + "</figcaption>\n</figure>\n";
    ++index;
  }
  std::string failed;
  for (const auto& r : rows)
    if (sweep::IsFailed(r["status"].get<std::string>())) {
      std::string axes;
      for (auto it = r["axes"].begin(); it != r["axes"].end(); ++it)
        axes += (axes.empty() ? "" : ", ") + it.key() + "=" + AxisValueText(s, it.key(), *it);
      failed += "<tr><td>" + XmlEscape(ShortValueText(r.value("id", Json()))) + "</td><td>" + XmlEscape(axes) +
                "</td><td>" + XmlEscape(r["status"].get<std::string>()) + "</td><td>" +
                XmlEscape(ShortValueText(r.value("error", Json()), 2000)) + "</td></tr>\n";
    }
  if (!failed.empty())
    h += "<h2>Failed points</h2>\n<table>\n<tr><th>id</th><th>axes</th><th>status</th><th>error</th></tr>\n" + failed +
         "</table>\n";
  h += std::string(kFigureCheckScript) + "</body>\n</html>\n";
  return h;
}

}  // namespace gig::plot
