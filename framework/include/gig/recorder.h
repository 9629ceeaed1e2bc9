// Result recording: every step of a run as data. At the end (or when the run
// stops early) it writes <dir>/run.json and <dir>/steps.csv, each through a
// temporary file and a rename, so a result is never half-written.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gig/engine.h"

namespace gig {

class RunRecorder : public RunObserver {
 public:
  explicit RunRecorder(const Composition& composition);
  void OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) override;

  // The whole result document: config, plugins, model, steps, summary.
  Json Result(const RunOutcome& outcome, double wall_seconds, const std::string& status) const;
  // Writes run.json and steps.csv into `dir` (created if needed).
  void Write(const std::string& dir, const Json& result) const;

  const Json& steps() const { return steps_; }
  // Called after every step (e.g. a progress display); may be empty.
  std::function<void(const Json& step)> on_step;

 private:
  const Composition& composition_;
  Json steps_ = Json::array();
  int solver_failures_ = 0;  // updates whose solve was not usable
  std::vector<std::string> csv_header_;
  std::vector<std::vector<std::string>> csv_rows_;
};

// Writes `content` to `path` via `path.tmp` and rename.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace gig
