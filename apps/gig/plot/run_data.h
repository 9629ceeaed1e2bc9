// A run result (run.json, format_version 3 to 6) read for drawing: the game's
// value and the follower's at every step, the players' values, the realised
// events, the words the game's results are spoken in and, for a run whose
// model has robots (the MAS game), the robots' positions, weights and links.
// Reading checks the whole document first, so a figure never starts from
// bad data.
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
using gig::kOldestRunFormatVersion;
using gig::IsReadableRunFormat;

// Limits on a run.json, which is untrusted: beyond them it is refused (exit
// status 2) before anything is drawn. Far above what a run writes (the
// paper's case 1 is about 0.3 MB, nested 8 levels deep).
inline constexpr std::size_t kMaxRunFileBytes = std::size_t{64} << 20;  // 64 MiB
inline constexpr int kMaxRunJsonDepth = 64;              // nested arrays and objects
inline constexpr int kMaxRunStep = 100'000'000;          // step numbers, event windows
inline constexpr double kMaxRunCoordinate = 1e9;         // |x|, |y|, |z|, altitudes
inline constexpr double kMaxRunValue = 1e12;             // |values|, weights, deficits, seconds
inline constexpr std::size_t kMaxRunNameBytes = 200;     // value_name, the language's words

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

// How the game's results speak (run.json "language"): λ₂, "algebraic
// connectivity", "cut", "robot" for the MAS game; P, "market price",
// "reaction", "firm" for a market. Untrusted text like every name.
struct Language {
  std::string value_symbol, value_name, follower_action, part;
};

// One value of a series (a compared follower, a player) at a step.
struct SeriesValue {
  std::size_t series = 0;
  double value = 0;
};

struct StepData {
  int step = 0;
  double value = 0;                       // the game's value (RunData::value_name)
  std::optional<double> follower_value;   // under the follower's best response
  // Recorded values only, so that memory follows the file's size: under
  // each compared follower's response (index into RunData::compared) and
  // of each player's move (index into RunData::move_players; none when it
  // skipped or its value was null).
  std::vector<SeriesValue> compared, player_values;
  std::vector<std::string> active_events;
  // The MAS game only (RunData::has_robots).
  std::vector<LinkEnds> follower_cut;     // the follower's action: the links it cuts
  std::vector<int> follower_robots;       // and the robots it removes (run.json version 7)
  std::vector<Point3> positions;          // one per robot
  std::vector<double> weights;            // one per link (may be empty)
  std::vector<int> spoofed, failed;       // robot indices
  std::vector<LinkEnds> jammed;
};

struct EventInfo {
  std::string name, plugin;
  int start = 0;
  std::optional<int> end;  // last step; none = for good
  std::vector<int> robots;          // the MAS game only
  std::vector<LinkEnds> links;      // the MAS game only
  std::optional<double> value_before, value_min, deficit;  // of the game's value
  std::optional<int> steps_to_recover;
};

struct SummaryInfo {
  int steps = 0;
  bool converged = false;
  int solver_failures = 0, solves = 0;
  std::optional<double> value, follower_value, solve_seconds, wall_seconds;
  // The follower's action at the end: its links for the MAS game (in
  // RunData::steps.back().follower_cut), compact JSON text for other games.
  std::string follower_action_text;
};

struct RunData {
  std::string path;        // the file read
  std::string status;      // converged | step-limit | solver-failures | aborted
  std::string gig_version;
  std::string value_name;           // the game's value key: "lambda2", "price"
  Language language;
  // A model with robots (the MAS game): robots, layers, links and the steps'
  // positions are read and checked; otherwise they stay empty.
  bool has_robots = false;
  std::vector<std::string> robots;  // ids, e.g. "uav.1"
  std::vector<int> robot_layer;     // layer index of each robot
  std::vector<LayerInfo> layers;
  std::vector<LinkInfo> links;
  std::vector<StepData> steps;      // step 0 (the start) first
  std::vector<std::string> compared;      // compared followers, in order of appearance
  std::vector<std::string> move_players;  // players with a move, in order of appearance
  std::vector<EventInfo> events;
  SummaryInfo summary;
  std::vector<std::string> players;  // from the config
  // The follower whose response is recorded (follower_value), from the
  // config: `assess`, else the first follower a player anticipates (as the
  // engine chooses it); "" when the config names none.
  std::string assessed_by;
  std::string config_json;          // the config as run, pretty-printed

  // Index of the link joining a and b (either order), or -1.
  int FindLink(LinkEnds ends) const;
};

// "the cut of jamming-exact" (the follower's action, of the follower named
// in run.assessed_by), or "the follower’s cut" when none is named.
std::string AssessedAction(const RunData& run);

// Reads and checks `path` (at most kMaxRunFileBytes). Throws RunFileError.
RunData LoadRun(const std::string& path);

// The same for a document held in memory; `name` stands for the file. The
// whole document is checked: well-formed UTF-8, nesting within
// kMaxRunJsonDepth, every key read of the right type and range, with the
// key path named in the error ("steps[3].positions[1][0]: ...").
RunData ParseRun(const std::string& text, const std::string& name);

}  // namespace gig::plot
