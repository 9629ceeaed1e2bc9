#include "sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "figure.h"
#include "gig/bounded_json.h"
#include "gig/file_kind.h"
#include "point_run.h"
#include "style.h"
#include "svg_text.h"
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

// The label of an axis value: a short text, whatever the value is.
std::string ValueText(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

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

std::string GroupText(const Json& group) {
  std::string out;
  for (auto it = group.begin(); it != group.end(); ++it) out += (out.empty() ? "" : ", ") + it.key() + "=" + ValueText(*it);
  return out.empty() ? "all points" : out;
}

// The group's values alone, for a tick label (the axes are the x label).
std::string ValuesText(const Json& group) {
  std::string out;
  for (auto it = group.begin(); it != group.end(); ++it) out += (out.empty() ? "" : ", ") + ValueText(*it);
  return out.empty() ? "all points" : out;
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

std::vector<FigureScript> SweepFigures(const SweepData& s, const FigureOptions&) {
  std::vector<Json> rows(s.doc["points"].begin(), s.doc["points"].end());
  const std::string axis = Axis(s);
  const auto by_axis = sweep::Aggregate(Grouping(s, axis.empty() ? std::vector<std::string>{} : std::vector<std::string>{axis}), rows);
  const auto by_group = sweep::Aggregate(Grouping(s, s.group_by), rows);
  // gnuplot given nothing but NaN fails with a message of its own: say it here.
  const bool any_value = std::any_of(rows.begin(), rows.end(), [&](const Json& r) {
    return sweep::IsFinished(r["status"].get<std::string>()) &&
           std::any_of(s.metrics.begin(), s.metrics.end(), [&](const std::string& m) { return r.value(m, Json()).is_number(); });
  });
  if (!any_value)
    throw NothingToPlotError("nothing to plot: no point of " + s.path + " finished with a value of " +
                             (s.metrics.empty() ? std::string("any metric (it aggregates none)") : Joined(s.metrics)) +
                             " (" + StatusCounts(rows) + ")");
  std::vector<FigureScript> out;
  for (const auto& metric : s.metrics) {
    // Mean and band per value of the axis, at positions 0, 1, ... labelled by the values.
    {
      FigureScript fig;
      fig.name = FileStem(metric) + "-vs-axis";
      fig.title = metric + " against " + (axis.empty() ? std::string("the points") : axis) +
                  ": mean and 95 % Student-t interval";
      ScriptBuilder b;
      std::vector<std::string> band, means, dots;
      std::map<std::string, int> position;
      int x = 0;
      for (const auto& st : by_axis) {
        if (st.metric != metric) continue;
        const Json value = axis.empty() ? Json("all") : st.group[axis];
        position[value.dump()] = x;
        if (st.mean)
          means.push_back(std::to_string(x) + " " + Num(*st.mean) + " " + DataText(ValueText(value)) + " " +
                          std::to_string(st.n));
        else
          means.push_back(std::to_string(x) + " NaN " + DataText(ValueText(value)) + " 0");
        if (st.low) band.push_back(std::to_string(x) + " " + Num(*st.low) + " " + Num(*st.high));
        ++x;
      }
      bool any_mean = false;
      for (const auto& st : by_axis) any_mean = any_mean || (st.metric == metric && st.mean);
      for (const auto& r : rows)
        if (sweep::IsFinished(r["status"].get<std::string>()) && r.value(metric, Json()).is_number()) {
          const Json value = axis.empty() ? Json("all") : r["axes"][axis];
          dots.push_back(std::to_string(position[value.dump()]) + " " + Num(r[metric].get<double>()));
        }
      if (!any_mean) continue;  // no finished point has this metric
      if (!band.empty()) {
        fig.data += b.Block("band", band);
        b.Element("$band using 1:2:3 with filledcurves fs transparent solid 0.25 noborder lc rgb '#0072b2' "
                  "title '95 % interval (Student t)'",
                  "interval band");
      }
      if (!dots.empty()) {
        fig.data += b.Block("points", dots);
        b.Element("$points using 1:2 with points pt 7 ps 0.4 lc rgb '#7f7f7f' title 'points'", "points");
      }
      fig.data += b.Block("means", means);
      b.Element("$means using 1:2:xtic(3) with linespoints lw 2 pt 7 lc rgb '#0072b2' title 'mean'", "mean");
      fig.body = CommonSettings() + "set xrange [-0.5:" + Num(x - 0.5) + "]\nset xlabel " +
                 GpString(axis.empty() ? std::string("points") : axis) + "\nset ylabel " + GpString(metric) +
                 "\nset key outside top center horizontal\n" + b.Command("plot");
      fig.labels = b.labels();
      out.push_back(std::move(fig));
    }
    // The distribution per group: every finished point, spread a little across its group's position.
    {
      FigureScript fig;
      fig.name = FileStem(metric) + "-per-group";
      fig.title = metric + " per group: every finished point, and the median";
      ScriptBuilder b;
      std::map<std::string, int> position;
      std::vector<std::string> medians;
      int x = 0;
      for (const auto& st : by_group) {
        if (st.metric != metric) continue;
        position[st.group.dump()] = x;
        medians.push_back(std::to_string(x) + " " + (st.median ? Num(*st.median) : "NaN") + " " +
                          DataText(ValuesText(st.group)));
        ++x;
      }
      std::vector<std::string> dots;
      std::map<int, int> seen;
      for (const auto& r : rows) {
        if (!sweep::IsFinished(r["status"].get<std::string>()) || !r.value(metric, Json()).is_number()) continue;
        Json g = Json::object();
        for (const auto& a : s.group_by) g[a] = r["axes"][a];
        const int at = position[g.dump()];
        const int k = seen[at]++;
        const double jitter = 0.3 * (static_cast<double>((k * 37) % 21) / 20.0 - 0.5);  // deterministic spread
        dots.push_back(Num(at + jitter) + " " + Num(r[metric].get<double>()));
      }
      if (dots.empty()) continue;
      fig.data += b.Block("dots", dots);
      b.Element("$dots using 1:2 with points pt 7 ps 0.8 lc rgb '#0072b2' title 'points'", "points");
      fig.data += b.Block("medians", medians);
      b.Element("$medians using 1:2:(0.3):xtic(3) with xerrorbars pt 0 lw 2 lc rgb '#d55e00' title 'median'", "median");
      fig.body = CommonSettings() + "set xrange [-0.5:" + Num(x - 0.5) + "]\nset xtics rotate by -20\nset ylabel " +
                 GpString(metric) + "\nset key outside top center horizontal\n" + b.Command("plot");
      fig.labels = b.labels();
      out.push_back(std::move(fig));
    }
  }
  if (out.empty())
    throw NothingToPlotError("nothing to plot: no finished point of " + s.path + " recorded a metric (" +
                             StatusCounts(rows) + ")");
  return out;
}

std::string SweepReportHtml(const SweepData& s, const std::vector<DrawnFigure>& figures, const std::string& folder) {
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream t;
    t << in.rdbuf();
    return t.str();
  };
  std::vector<Json> rows(s.doc["points"].begin(), s.doc["points"].end());
  const auto stats = sweep::Aggregate(Grouping(s, s.group_by), rows);
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>gig sweep " +
                  XmlEscape(s.path) +
                  "</title>\n<style>\nbody{font-family:sans-serif;max-width:1100px;margin:auto}"
                  "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}\n"
                  "</style>\n</head>\n<body>\n<h1>gig sweep</h1>\n<p>" +
                  XmlEscape(s.path) + "</p>\n";
  const Json counts = s.doc.value("counts", Json::object());
  h += "<h2>Points</h2>\n<table>\n";
  for (const char* k : {"points", "finished", "failed", "solver_failures", "pending"})
    h += "<tr><th>" + std::string(k) + "</th><td>" + XmlEscape(counts.value(k, Json()).dump()) + "</td></tr>\n";
  h += "</table>\n<h2>Axes</h2>\n<table>\n<tr><th>axis</th><th>values</th></tr>\n";
  for (const auto& a : s.doc["axes"]) {
    std::string values;
    for (const auto& v : a.value("values", Json::array())) values += (values.empty() ? "" : ", ") + ValueText(v);
    h += "<tr><td>" + XmlEscape(a["name"].get<std::string>()) + "</td><td>" + XmlEscape(values) + "</td></tr>\n";
  }
  h += "</table>\n<h2>Statistics</h2>\n<p>Over the finished points of each group: mean, median, sample standard "
       "deviation and the 95 % Student-t interval of the mean (none for n &lt; 2).</p>\n<table>\n<tr><th>group</th>"
       "<th>metric</th><th>n</th><th>mean</th><th>median</th><th>std</th><th>95 % interval</th></tr>\n";
  auto opt = [](const std::optional<double>& v) { return v ? Num(*v) : std::string("–"); };
  for (const auto& st : stats)
    h += "<tr><td>" + XmlEscape(GroupText(st.group)) + "</td><td>" + XmlEscape(st.metric) + "</td><td>" +
         std::to_string(st.n) + "</td><td>" + opt(st.mean) + "</td><td>" + opt(st.median) + "</td><td>" +
         opt(st.stddev) + "</td><td>" +
         (st.low ? "[" + Num(*st.low) + ", " + Num(*st.high) + "] (Student t, n=" + std::to_string(st.n) + ")" : "–") +
         "</td></tr>\n";
  h += "</table>\n<h2>Figures</h2>\n";
  int index = 0;
  for (const auto& f : figures) {
    h += "<figure id=\"figure-" + XmlEscape(f.name) + "\">\n";
    for (const auto& file : f.files)
      if (std::filesystem::path(file).extension() == ".svg")
        h += InlineSvg(read(std::filesystem::path(folder) / file), "f" + std::to_string(index) + "-") + "\n";
    h += "<figcaption>" + XmlEscape(f.title) + "</figcaption>\n</figure>\n";
    ++index;
  }
  std::string failed;
  for (const auto& r : rows)
    if (sweep::IsFailed(r["status"].get<std::string>()))
      failed += "<tr><td>" + XmlEscape(ValueText(r.value("id", Json()))) + "</td><td>" + XmlEscape(r["axes"].dump()) +
                "</td><td>" + XmlEscape(r["status"].get<std::string>()) + "</td><td>" +
                XmlEscape(ValueText(r.value("error", Json()))) + "</td></tr>\n";
  if (!failed.empty())
    h += "<h2>Failed points</h2>\n<table>\n<tr><th>id</th><th>axes</th><th>status</th><th>error</th></tr>\n" + failed +
         "</table>\n";
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace gig::plot
