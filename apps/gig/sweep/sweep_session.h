// A sweep as the process that owns its folder runs it (the only process of a
// serial sweep, rank 0 of an MPI one): read and check the sweep file and
// every point before anything runs, lock DIR, find what is done, record rows
// as they arrive, write the tables, say how it went.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gig/output_folder.h"
#include "gig/registry.h"
#include "gig/stopping.h"
#include "sweep_plan.h"
#include "sweep_table.h"

namespace gig::sweep {

// Exit statuses beside those of `gig run` (0, 2, 3, 130, 143): some points
// failed (aborted or not run at all); the sweep went on with the others.
inline constexpr int kExitSomePointsFailed = 4;

struct SweepOptions {
  std::string sweep_file;
  std::string dir;
  bool retry_failed = false;  // run failed points again
  bool quiet = false;         // no line per point
  const StopFlag* stop = nullptr;
};

// The check of every point before any runs: CheckPoints in one process; an
// MPI sweep's ranks share it (sweep_check_share.h).
using PointsCheck = std::function<std::vector<CheckedPoint>(const SweepPlan&, const PointMaker&, const Registry&)>;

class SweepSession {
 public:
  // Everything before the first point runs. Throws ConfigError, PluginError
  // (bad sweep file, bad axis, bad point config) or OutputError (DIR cannot
  // be used, another sweep holds it): exit status 2, no point folder made.
  SweepSession(const SweepOptions& options, std::ostream& out, const PointsCheck& check = CheckPoints);
  ~SweepSession();

  const SweepPlan& plan() const { return plan_; }
  const Registry& registry() const { return *registry_; }
  const PointMaker& maker() const { return *maker_; }
  const std::string& config_hash(std::size_t index) const { return checked_hashes_[index]; }
  const std::string& dir() const { return options_.dir; }
  // The points to run, in point order.
  const std::vector<std::size_t>& pending() const { return pending_; }

  void Record(const Json& row);
  // Writes sweep.csv, summary.csv and sweep.json, prints the statistics and
  // returns the exit status: 128 + signal when stopped, 4 when some point
  // failed, 3 when some point had solver failures, else 0.
  int Finish(int stopped_by);

 private:
  // On stderr as "gig sweep: warning: ...", at most 10 lines.
  static void PrintWarnings(const std::vector<std::string>& warnings);
  SweepOptions options_;
  std::ostream& out_;
  SweepPlan plan_;
  std::unique_ptr<Registry> registry_;
  std::unique_ptr<PointMaker> maker_;
  std::vector<std::string> checked_hashes_;
  std::optional<OutputFolder> lock_;
  std::unique_ptr<SweepLedger> ledger_;
  std::vector<std::size_t> pending_;
  std::size_t done_ = 0;
};

// Runs the pending points one after the other in this process; stops
// (after the point under way) when options.stop is set. Returns the exit status.
int RunSerial(SweepSession& session, const StopFlag* stop);

}  // namespace gig::sweep
