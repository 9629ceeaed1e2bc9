#include "sweep_table.h"

#include <map>

#include "gig/output_folder.h"
#include "point_run.h"
#include "sweep_stats.h"

#ifndef GIG_APP_VERSION
#define GIG_APP_VERSION "unknown"
#endif

namespace gig::sweep {

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string& c = cells[i];
    if (i) out += ',';
    if (c.find_first_of(",\"\r\n") != std::string::npos || (!c.empty() && (c.front() == ' ' || c.back() == ' '))) {
      out += '"';
      for (char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      out += '"';
    } else {
      out += c;
    }
  }
  return out + "\n";
}

std::string CellText(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

namespace {

const Axis* AxisNamed(const SweepFile& file, const std::string& name) {
  for (const auto& a : file.axes)
    if (a.name == name) return &a;
  return nullptr;
}

// `text` cut to `max_chars` code points, the last one an ellipsis.
std::string Cut(const std::string& text, std::size_t max_chars) {
  std::size_t chars = 0, keep = 0;  // keep: bytes of the first max_chars - 1 code points
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // a continuation byte
    if (chars == max_chars - 1) keep = i;
    if (++chars > max_chars) return text.substr(0, keep) + "…";
  }
  return text;
}

}  // namespace

std::string LabelOf(const SweepFile& file, const std::string& axis, const Json& value) {
  const Axis* a = AxisNamed(file, axis);
  if (!a || a->labels.empty()) return "";
  for (std::size_t i = 0; i < a->values.size() && i < a->labels.size(); ++i)
    if (ToJson(a->values[i]) == value) return a->labels[i];
  return "";
}

bool HasLabels(const SweepFile& file, const std::string& axis) {
  const Axis* a = AxisNamed(file, axis);
  return a && !a->labels.empty();
}

std::string ShortValueText(const SweepFile& file, const std::string& axis, const Json& value, std::size_t max_chars) {
  const std::string label = LabelOf(file, axis, value);
  return Cut(label.empty() ? CellText(value) : label, max_chars);
}

std::string AxesText(const SweepFile& file, const Json& axes) {
  std::string out;
  for (const auto& a : file.axes)
    if (axes.is_object() && axes.contains(a.name))
      out += (out.empty() ? "" : ", ") + a.name + "=" + ShortValueText(file, a.name, axes[a.name]);
  return Cut(out, kMaxAxesChars);
}

std::vector<std::string> SweepColumns(const SweepFile& file) {
  std::vector<std::string> columns{"index", "id"};
  for (const auto& a : file.axes) {
    columns.push_back(a.name);
    if (!a.labels.empty()) columns.push_back(a.name + " label");
  }
  columns.push_back("status");
  for (const auto& m : RowMetrics()) columns.push_back(m);
  columns.push_back("error");
  return columns;
}

std::string SweepCsv(const SweepFile& file, const std::vector<Json>& rows) {
  std::string out = CsvLine(SweepColumns(file));
  for (const Json& row : rows) {
    std::vector<std::string> cells{CellText(row["index"]), CellText(row["id"])};
    for (const auto& a : file.axes) {
      cells.push_back(CellText(row["axes"][a.name]));
      if (!a.labels.empty()) cells.push_back(LabelOf(file, a.name, row["axes"][a.name]));
    }
    cells.push_back(CellText(row["status"]));
    for (const auto& m : RowMetrics()) cells.push_back(CellText(row[m]));
    cells.push_back(CellText(row["error"]));
    out += CsvLine(cells);
  }
  return out;
}

SweepLedger::SweepLedger(const SweepPlan& plan, std::string dir, std::vector<Json> rows,
                         std::vector<CheckedPoint> checked, std::chrono::milliseconds interval)
    : plan_(plan), dir_(std::move(dir)), rows_(std::move(rows)), checked_(std::move(checked)), interval_(interval),
      last_write_(std::chrono::steady_clock::now()) {}

void SweepLedger::Record(Json row) {
  const std::size_t index = row["index"].get<std::size_t>();
  if (index >= rows_.size()) return;
  rows_[index] = std::move(row);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_write_ >= interval_) {
    WriteCsv();
    last_write_ = now;
  }
}

void SweepLedger::WriteCsv() const { WriteFileAtomically(dir_ + "/sweep.csv", SweepCsv(plan_.file, rows_)); }

std::size_t SweepLedger::Count(bool (*pred)(const std::string&)) const {
  std::size_t n = 0;
  for (const auto& r : rows_) n += pred(r.value("status", "")) ? 1 : 0;
  return n;
}

std::size_t SweepLedger::CountStatus(const std::string& status) const {
  std::size_t n = 0;
  for (const auto& r : rows_) n += r.value("status", "") == status ? 1 : 0;
  return n;
}

SweepLedger::Summary SweepLedger::Summarise() const {
  Summary s;
  std::vector<Json> configs;
  for (const auto& c : checked_) configs.push_back(c.config);
  s.stats = Aggregate(plan_.file, rows_, configs);
  for (const auto& c : checked_) s.warnings.insert(s.warnings.end(), c.warnings.begin(), c.warnings.end());
  s.generator_warnings = s.warnings.size();
  for (auto& w : ZeroWidthWarnings(s.stats)) s.warnings.push_back(std::move(w));
  if (plan_.file.pairing.enabled()) {
    s.paired = AggregatePaired(plan_, rows_, configs);
    for (auto& w : PairedWarnings(plan_.file, s.paired)) s.warnings.push_back(std::move(w));
  }
  return s;
}

SweepLedger::Summary SweepLedger::WriteAll() const {
  const Summary summary = Summarise();
  const auto& stats = summary.stats;
  const bool paired = plan_.file.pairing.enabled();
  WriteCsv();
  WriteFileAtomically(dir_ + "/summary.csv", paired ? PairedSummaryCsv(plan_.file, stats, summary.paired)
                                                    : SummaryCsv(plan_.file, stats));
  Json doc = Json::object();
  doc["format"] = "gig-sweep";
  doc["sweep_format_version"] = kSweepFormatVersion;
  doc["gig_version"] = GIG_APP_VERSION;
  doc["sweep_file"] = plan_.file.file;
  doc["base_config"] = plan_.file.config.empty() ? Json() : Json(plan_.file.config);
  doc["sweep"] = plan_.file.as_run;
  Json axes = Json::array();
  for (const auto& a : plan_.file.axes) {
    Json values = Json::array();
    for (const auto& v : a.values) values.push_back(ToJson(v));
    Json axis = {{"name", a.name},
                 {"kind", a.kind == Axis::Kind::kSet ? "set" : a.kind == Axis::Kind::kSeed ? "seed" : "repeat"},
                 {"path", a.path},
                 {"values", values}};
    // Only when given, so that a sweep without them writes what it wrote before.
    if (!a.generator_key.empty()) axis["generator_key"] = a.generator_key;
    if (!a.labels.empty()) axis["labels"] = a.labels;
    axes.push_back(std::move(axis));
  }
  doc["axes"] = axes;
  doc["group_by"] = plan_.file.group_by;
  doc["metrics"] = plan_.file.metrics;
  // Every plugin any point uses, once, with its version.
  std::map<std::string, Json> plugins;
  for (const auto& c : checked_)
    for (const auto& p : c.plugins)
      if (p.is_object() && p.contains("name")) plugins.emplace(p["name"].dump(), p);
  doc["plugins"] = Json::array();
  for (const auto& [name, p] : plugins) doc["plugins"].push_back(p);
  Json counts = {{"points", rows_.size()},
                 {"finished", Count(IsFinished)},
                 {"failed", Count(IsFailed)},
                 {"solver_failures", CountStatus("solver-failures")},
                 {"pending", rows_.size() - Count(IsFinished) - Count(IsFailed)}};
  doc["counts"] = counts;
  doc["statistics"] = StatisticsJson(stats);
  doc["interval_method"] = std::string(kIntervalMethod) + " interval of the mean (t quantile 0.975, n-1 degrees of freedom); none for n < 2";
  if (paired) {
    doc["pairing"] = PairingJson(plan_.file);
    doc["paired_statistics"] = PairedStatisticsJson(summary.paired);
  }
  // Only when there is something to warn about (zero-width intervals, pairs left out).
  if (!summary.warnings.empty()) doc["warnings"] = summary.warnings;
  // follower_value in the assessor's words, when every point says the same.
  std::string words;
  bool one = true;
  for (const auto& c : checked_) {
    if (c.follower_words.empty()) continue;
    if (!words.empty() && words != c.follower_words) one = false;
    words = c.follower_words;
  }
  if (one && !words.empty()) doc["follower_words"] = words;
  Json points = Json::array();
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    Json p = rows_[i];
    p["config"] = i < checked_.size() ? checked_[i].config : Json();
    points.push_back(std::move(p));
  }
  doc["points"] = points;
  WriteFileAtomically(dir_ + "/sweep.json", doc.dump(1) + "\n");
  return summary;
}

}  // namespace gig::sweep
