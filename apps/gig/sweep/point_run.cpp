#include "point_run.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gig/bounded_json.h"
#include "gig/output_folder.h"
#include "gig/result_pair.h"
#include "gig/runner.h"

namespace gig::sweep {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPointRecord = "point.json";
constexpr std::uintmax_t kMaxRunJsonBytes = 64u << 20;

// The file's text, or nullopt when it is missing, too large or unreadable.
std::optional<std::string> ReadSmallFile(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec || size > kMaxRunJsonBytes) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Json ParseFile(const fs::path& p) {
  const auto text = ReadSmallFile(p);
  if (!text) return Json();
  Json j = ParseBoundedJsonOrDiscarded(*text);
  return j.is_object() ? j : Json();
}

Json Number(const Json& object, const char* key) {
  return object.is_object() && object.contains(key) && object[key].is_number() ? object[key] : Json();
}

// The row of a run.json (its summary and status).
Json RowFromRun(const Point& point, const Json& run, const std::string& config_hash) {
  Json row = EmptyRow(point, run.value("status", "failed"), config_hash);
  const Json summary = run.value("summary", Json::object());
  row["value"] = Number(summary, run.value("value_name", "value").c_str());
  row["follower_value"] = Number(summary, "follower_value");
  row["steps"] = Number(summary, "steps");
  row["solves"] = Number(summary, "solves");
  row["solver_failures"] = Number(summary, "solver_failures");
  row["wall_seconds"] = Number(summary, "wall_seconds");
  row["epsilon"] = Number(run.value("certificate", Json::object()), "epsilon");
  return row;
}

void WriteRecord(const std::string& dir, const Json& row) {
  Json record = Json::object();
  for (const char* key : {"index", "id", "axes", "config_hash", "status", "error"}) record[key] = row[key];
  WriteFileAtomically(dir + "/" + kPointRecord, record.dump(2) + "\n");
}

}  // namespace

bool IsFinished(const std::string& s) { return s == "converged" || s == "step-limit" || s == "solver-failures"; }
bool IsFailed(const std::string& s) { return s == "aborted" || s == "failed"; }

std::string PointDir(const std::string& sweep_dir, const Point& point) {
  return sweep_dir + "/points/" + point.id;
}

Json EmptyRow(const Point& point, const std::string& status, const std::string& config_hash) {
  Json row = Json::object();
  row["index"] = point.index;
  row["id"] = point.id;
  row["axes"] = point.axes;
  row["status"] = status;
  for (const auto& m : RowMetrics()) row[m] = nullptr;
  row["error"] = "";
  row["config_hash"] = config_hash;
  return row;
}

Json ReadPoint(const std::string& sweep_dir, const Point& point, const std::string& config_hash) {
  const fs::path dir = PointDir(sweep_dir, point);
  const Json record = ParseFile(dir / kPointRecord);
  const bool record_matches = record.is_object() && record.value("config_hash", "") == config_hash &&
                              record.value("id", "") == point.id;
  const std::string error = record_matches && record["error"].is_string() ? record["error"].get<std::string>() : "";
  const fs::path run_path = dir / "run.json";
  if (const auto text = ReadSmallFile(run_path)) {
    const Json run = ParseBoundedJsonOrDiscarded(*text);
    const bool whole = run.is_object() && run.contains("config") && run["status"].is_string() &&
                       run.contains("summary") && !ResultPairProblem(run_path.string(), *text);
    if (whole && ConfigHash(run["config"]) == config_hash) {
      const std::string status = run["status"].get<std::string>();
      if (IsFinished(status) || status == "aborted") {
        Json row = RowFromRun(point, run, config_hash);
        row["error"] = error;
        return row;
      }
    }
  }
  if (record_matches && record.value("status", "") == "failed") {
    Json row = EmptyRow(point, "failed", config_hash);
    row["error"] = error;
    return row;
  }
  return EmptyRow(point, "pending", config_hash);
}

Json RunPoint(const Registry& registry, const PointMaker& maker, const Point& point, const std::string& config_hash,
              const std::string& sweep_dir, const StopFlag* stop, int& stopped_by) {
  stopped_by = 0;
  const std::string dir = PointDir(sweep_dir, point);
  std::error_code ec;
  fs::create_directories(dir, ec);
  fs::remove(fs::path(dir) / kPointRecord, ec);  // an older outcome says nothing about this run
  Json row;
  try {
    RunOptions options;
    options.output_dir = dir;
    options.on_note = [](const std::string&) {};  // kept in run.json's notes
    options.stop = stop;
    const RunReport report = RunDocument(registry, maker.Make(point), options);
    row = RowFromRun(point, report.result, config_hash);
    if (report.stopped_by != 0) {
      stopped_by = report.stopped_by;
      row["status"] = "interrupted";
    }
  } catch (const std::exception& e) {
    // An aborted run wrote its run.json (status aborted); anything else wrote nothing.
    const Json run = ParseFile(fs::path(dir) / "run.json");
    row = run.is_object() && run.value("status", "") == "aborted" && run.contains("config") &&
                  ConfigHash(run["config"]) == config_hash
              ? RowFromRun(point, run, config_hash)
              : EmptyRow(point, "failed", config_hash);
    row["error"] = e.what();
  }
  // A finished point is its run.json; only a failure needs a record of its
  // own (its error, and for a point that wrote nothing, that it failed).
  // Skipping it for the others saves two fsyncs per point.
  if (IsFailed(row["status"].get<std::string>())) try {
    WriteRecord(dir, row);
  } catch (const std::exception& e) {
    if (row["error"] == "") row["error"] = std::string("cannot record the point: ") + e.what();
  }
  return row;
}

}  // namespace gig::sweep
