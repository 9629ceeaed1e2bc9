// A run result (run.json) read for drawing: the model, every step's
// positions, weights and connectivity, and the realised events. Reading
// checks the whole document first, so a figure never starts from bad data.
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gig/bounded_json.h"
#include "gig/error.h"
#include "gig/result_pair.h"

namespace gig::plot {

// Why a run.json cannot be drawn. what() names the file, what is wrong and,
// for a malformed document, the key path ("steps[3].positions[1]: ...").
class RunFileError : public Error {
 public:
  enum class Kind {
    kUnreadable,     // cannot open or read the file
    kTruncated,      // the JSON ends early (a copy cut short, a run killed while writing)
    kNotJson,        // not JSON at all
    kNotGigResult,   // JSON, but not a gig run result
    kOtherVersion,   // a gig run result of another format_version
    kMalformed,      // a gig run result with a missing or wrong key
  };
  RunFileError(Kind kind, const std::string& message) : Error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// The run.json format this reader understands: the recorder's (gig/result_pair.h).
using gig::kRunFormatVersion;

// Limits on a run.json, which is untrusted: beyond them it is refused (exit
// status 2) before anything is drawn. Far above what a run writes (the
// paper's case 1 is about 0.3 MB, nested 8 levels deep).
inline constexpr std::size_t kMaxRunFileBytes = std::size_t{64} << 20;  // 64 MiB
inline constexpr int kMaxRunJsonDepth = 64;              // nested arrays and objects
inline constexpr int kMaxRunStep = 100'000'000;          // step numbers, event windows
inline constexpr double kMaxRunCoordinate = 1e9;         // |x|, |y|, |z|, altitudes
inline constexpr double kMaxRunValue = 1e12;             // |λ₂|, weights, deficits, seconds

struct Point3 {
  double x = 0, y = 0, z = 0;
};

using LinkEnds = std::pair<int, int>;  // robot indices, in model order

struct LinkInfo {
  LinkEnds robots;
  bool cross_layer = false;
  bool is_protected = false;
};

struct LayerInfo {
  std::string name;
  double altitude = 0;
  std::vector<int> robots;  // robot indices
};

struct StepData {
  int step = 0;
  double lambda2 = 0;
  std::optional<double> lambda2_attacked;  // under the exact worst attack
  std::optional<double> lambda2_greedy;    // under the greedy attack, when recorded
  std::vector<LinkEnds> worst_attack;      // the exact worst attack's links
  std::vector<Point3> positions;           // one per robot
  std::vector<double> weights;             // one per link (empty in older results)
  std::vector<std::string> active_events;
  std::vector<int> spoofed, failed;        // robot indices
  std::vector<LinkEnds> jammed;
};

struct EventInfo {
  std::string name, plugin;
  int start = 0;
  std::optional<int> end;  // last step; none = for good
  std::vector<int> robots;
  std::vector<LinkEnds> links;
  std::optional<double> lambda2_before, lambda2_min, deficit;
  std::optional<int> steps_to_recover;
};

struct SummaryInfo {
  int steps = 0;
  bool converged = false;
  int solver_failures = 0, solves = 0;
  std::optional<double> lambda2, lambda2_attacked, solve_seconds, wall_seconds;
};

struct RunData {
  std::string path;        // the file read
  std::string status;      // converged | step-limit | solver-failures | aborted
  std::string gig_version;
  std::vector<std::string> robots;  // ids, e.g. "uav.1"
  std::vector<int> robot_layer;     // layer index of each robot
  std::vector<LayerInfo> layers;
  std::vector<LinkInfo> links;
  std::vector<StepData> steps;      // step 0 (the start) first
  std::vector<EventInfo> events;
  SummaryInfo summary;
  std::vector<std::string> players;
  std::string config_json;          // the config as run, pretty-printed

  // Index of the link joining a and b (either order), or -1.
  int FindLink(LinkEnds ends) const;
};

// Reads and checks `path` (at most kMaxRunFileBytes). Throws RunFileError.
RunData LoadRun(const std::string& path);

// The same for a document held in memory; `name` stands for the file. The
// whole document is checked: well-formed UTF-8, nesting within
// kMaxRunJsonDepth, every key read of the right type and range, with the
// key path named in the error ("steps[3].positions[1][0]: ...").
RunData ParseRun(const std::string& text, const std::string& name);

}  // namespace gig::plot
