// Result recording: every step of a run as data, published at the end (or
// when the run stops early) as <dir>/run.json and <dir>/steps.csv through an
// OutputFolder (one result, never half-written, see output_folder.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gig/engine.h"
#include "gig/output_folder.h"

namespace gig {

class RunRecorder : public RunObserver {
 public:
  explicit RunRecorder(const Composition& composition);
  void OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) override;

  // Resuming: the steps a run recorded before. Each step the run takes again
  // must come out as recorded (timings aside); it is then kept as recorded,
  // else OnStep throws ResumeError saying that the run cannot be resumed.
  void ExpectSteps(Json recorded);

  // The whole result document: config, plugins, model, steps, summary.
  Json Result(const RunOutcome& outcome, double wall_seconds, const std::string& status) const;
  // steps.csv's text.
  std::string Table() const;
  // Publishes run.json and steps.csv in `folder`.
  void Write(const OutputFolder& folder, const Json& result) const;

  const Json& steps() const { return steps_; }
  // Called after every step (e.g. a progress display); may be empty.
  std::function<void(const Json& step)> on_step;

 private:
  Json Replayed(int step, const Json& computed) const;
  static Json WithoutTimings(Json step);
  void AddTableRow(const Json& step, const State& state);

  const Composition& composition_;
  Json steps_ = Json::array();
  Json expected_ = Json::array();
  int solver_failures_ = 0;  // updates whose solve was not usable
  std::vector<std::string> csv_header_;
  std::vector<std::vector<std::string>> csv_rows_;
};

}  // namespace gig
