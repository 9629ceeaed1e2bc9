// What a sweep writes beside its points: sweep.csv (one row per point, in
// point order), summary.csv (the statistics) and sweep.json (the sweep file
// as run, every point's resolved config and row, the statistics, the
// versions). The point folders are the truth; these are rebuilt from them
// by every `gig sweep` of the folder, each written atomically.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "paired_stats.h"
#include "sweep_plan.h"
#include "sweep_stats.h"

namespace gig::sweep {

inline constexpr int kSweepFormatVersion = 1;

// A CSV line of `cells` (RFC 4180 quoting where a cell needs it), ending in \n.
std::string CsvLine(const std::vector<std::string>& cells);
// A JSON value as a cell: "" for null, a string as it is, anything else as JSON.
std::string CellText(const Json& value);

// Labels (the sweep file's `labels:`): the label of `value` on the axis
// named `axis`, or "" when the axis has no labels or no such value.
std::string LabelOf(const SweepFile& file, const std::string& axis, const Json& value);
bool HasLabels(const SweepFile& file, const std::string& axis);
// A value as a line of text shows it: its label, else its text cut to
// `max_chars` characters (UTF-8 code points) with an ellipsis.
inline constexpr std::size_t kMaxValueChars = 40;
std::string ShortValueText(const SweepFile& file, const std::string& axis, const Json& value,
                           std::size_t max_chars = kMaxValueChars);
// A point's axes for its progress line, `name=value, ...`, at most
// kMaxAxesChars characters so that the line stays under 200.
inline constexpr std::size_t kMaxAxesChars = 90;
std::string AxesText(const SweepFile& file, const Json& axes);

// The columns of sweep.csv: index, id, the axes (a labelled axis: its
// column, then `<axis> label`), status, the row metrics, error.
std::vector<std::string> SweepColumns(const SweepFile& file);
std::string SweepCsv(const SweepFile& file, const std::vector<Json>& rows);

// Keeps the rows of every point and writes the files. sweep.csv is rewritten
// as rows arrive, at most once per `interval` (a row not yet written is
// still in its point's folder, and the next `gig sweep` finds it there).
class SweepLedger {
 public:
  SweepLedger(const SweepPlan& plan, std::string dir, std::vector<Json> rows, std::vector<CheckedPoint> checked,
              std::chrono::milliseconds interval = std::chrono::milliseconds(1000));
  void Record(Json row);
  // The statistics of the rows so far, and what to warn about.
  struct Summary {
    std::vector<Statistic> stats;
    std::vector<PairedStatistic> paired;  // none without pairing
    std::vector<std::string> warnings;  // the points' generator warnings first
    std::size_t generator_warnings = 0;  // how many of them (said before the points run)
  };
  Summary Summarise() const;
  // sweep.csv, summary.csv and sweep.json; returns the statistics written.
  // Throws Error when a file cannot be written.
  Summary WriteAll() const;
  void WriteCsv() const;
  const std::vector<Json>& rows() const { return rows_; }
  std::size_t Count(bool (*pred)(const std::string&)) const;
  std::size_t CountStatus(const std::string& status) const;

 private:
  const SweepPlan& plan_;
  std::string dir_;
  std::vector<Json> rows_;
  std::vector<CheckedPoint> checked_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_write_;
};

}  // namespace gig::sweep
