// One point of a sweep: running it as `gig run` would, into
// DIR/points/<id>/, and reading back what a folder holds, so that a finished
// point is never run again.
//
// A point's row (sweep.csv, sweep.json) is a JSON object: index, id, axes,
// status, value, follower_value, steps, solves, solver_failures,
// wall_seconds, epsilon (null when not recorded), error ("" when none),
// config_hash. Status: converged, step-limit, solver-failures (finished);
// aborted (the run broke; its run.json kept), failed (no run at all);
// interrupted, pending (to run).
#pragma once

#include <string>

#include "gig/registry.h"
#include "gig/stopping.h"
#include "sweep_plan.h"

namespace gig::sweep {

bool IsFinished(const std::string& status);  // converged, step-limit, solver-failures
bool IsFailed(const std::string& status);    // aborted, failed

// DIR/points/<id>
std::string PointDir(const std::string& sweep_dir, const Point& point);

// A row of the point with status `status` and no results.
Json EmptyRow(const Point& point, const std::string& status, const std::string& config_hash);

// What DIR/points/<id> holds for the point whose config as run has
// `config_hash`: a finished row (a complete run.json, matching its
// steps.csv, with that config hash and a final status), a failed row
// (aborted run.json, or the point's record of a failure, of that hash), or
// a pending row (nothing, an interrupted run, another config, a broken file).
Json ReadPoint(const std::string& sweep_dir, const Point& point, const std::string& config_hash);

// Runs the point into its folder; a failed point is also recorded in points/<id>/point.json.
// Never throws for a point that fails: the row says how. `stopped_by` is set
// to the signal when the run was interrupted.
Json RunPoint(const Registry& registry, const PointMaker& maker, const Point& point, const std::string& config_hash,
              const std::string& sweep_dir, const StopFlag* stop, int& stopped_by);

}  // namespace gig::sweep
