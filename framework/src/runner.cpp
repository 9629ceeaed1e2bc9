#include "gig/runner.h"

#include "gig/game_node.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "gig/certificate.h"
#include "gig/engine.h"
#include "gig/error.h"
#include "gig/follower_words.h"
#include "gig/resume.h"

namespace gig {

namespace {

std::string FollowerWordsOf(const Composition& composition) {
  const auto* own = dynamic_cast<const FollowerOutcomeWords*>(composition.assessor.get());
  return own ? own->OutcomeWords() : "";
}

// The recorder, then a look at the stop flag: a run asked to stop stops
// after the step under way (or before its next solve, see StoppableSolver).
class StopAfterStep : public RunObserver {
 public:
  StopAfterStep(RunRecorder& recorder, const StopFlag* stop) : recorder_(recorder), stop_(stop) {}
  void OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) override {
    recorder_.OnStep(step, state, moves);
    ThrowIfStopRequested(stop_);
  }

 private:
  RunRecorder& recorder_;
  const StopFlag* stop_;
};

void Publish(const RunRecorder& recorder, const OutputFolder& folder, const Json& result) {
  try {
    recorder.Write(folder, result);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " (no result written; " + folder.dir() +
                " holds what it held before)");
  }
}

// `verify: true`: the certificate of the result as it will be written, read
// back as `gig verify` reads it, so that both give the same certificate. A
// certificate that cannot be computed is recorded as such; the run stands.
Json CertificateOf(const Registry& registry, const Json& result) {
  try {
    return CertifyRun(registry, Json::parse(result.dump()), "run.json", CertificateOptions{});
  } catch (const Interrupted&) {
    throw;  // a stop request, not a certificate's failure
  } catch (const std::exception& e) {
    return Json{{"epsilon", nullptr},
                {"nash_conv", nullptr},
                {"certified", false},
                {"verdict", std::string("not certified: the certificate could not be computed: ") +
                                e.what()},
                {"players", Json::array()}};
  }
}

// Runs `composition`, recording into `folder` (null: nothing written);
// `recorded` are the steps to take again when resuming (null: none).
RunReport Execute(const Registry& registry, Composition& composition, const OutputFolder* folder,
                  const RunOptions& options, const Json* recorded) {
  RunRecorder recorder(composition);
  recorder.on_step = options.on_step;
  if (recorded) recorder.ExpectSteps(*recorded);
  // While the recorded steps are taken again, the folder still holds more
  // than the recorder: nothing is written if the run stops then.
  auto replaying = [&] { return recorded && recorder.steps().size() < recorded->size(); };
  std::unique_ptr<State> state = composition.game->InitialState();
  for (const std::string& note : composition.notes) {
    if (options.on_note)
      options.on_note(note);
    else
      std::cerr << "gig: note: " << note << "\n";
  }
  if (options.on_step_limit) options.on_step_limit(composition.dynamics->StepLimit());
  if (options.on_language) options.on_language(composition.game->Language());
  const std::shared_ptr<Solver> solver = StoppableSolver(composition.solver, options.stop);
  // Solvers of nodes inside the tree stop as the top one does.
  ForEachNestedSolver(composition.players, [&](std::shared_ptr<Solver>& nested) {
    nested = StoppableSolver(nested, options.stop);
  });
  StopAfterStep observer(recorder, options.stop);

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  RunReport report;
  try {
    report.outcome = composition.dynamics->Run(composition.players, *state, *solver,
                                               composition.schedule, observer);
  } catch (const Interrupted& e) {
    report.stopped_by = e.signal();
    report.result = recorder.Result(report.outcome, elapsed(), "interrupted");
    if (folder && !replaying()) Publish(recorder, *folder, report.result);
    return report;
  } catch (const ResumeError&) {
    throw;
  } catch (const std::exception& e) {
    if (!folder) throw;
    if (replaying())
      throw Error(std::string(e.what()) + " (while taking the recorded steps again; " +
                  folder->dir() + "/run.json is as it was)");
    Publish(recorder, *folder, recorder.Result(report.outcome, elapsed(), "aborted"));
    throw Error(std::string(e.what()) + " (the " + std::to_string(recorder.steps().size()) +
                " steps recorded so far are in " + folder->dir() + "/run.json, status \"aborted\")");
  }
  const std::string status = report.outcome.solver_failures > 0 ? "solver-failures"
                             : report.outcome.converged         ? "converged"
                                                                : "step-limit";
  report.result = recorder.Result(report.outcome, elapsed(), status);
  if (composition.verify) {
    try {
      report.result["certificate"] = CertificateOf(registry, report.result);
    } catch (const Interrupted& e) {  // the run is whole; its certificate was not finished
      report.stopped_by = e.signal();
      report.result["certificate"] = Json{{"epsilon", nullptr},
                                          {"nash_conv", nullptr},
                                          {"certified", false},
                                          {"verdict", "not certified: stopped by signal " +
                                                          std::to_string(e.signal()) +
                                                          " before the certificate was computed"},
                                          {"players", Json::array()}};
    }
  }
  if (folder) Publish(recorder, *folder, report.result);
  return report;
}

// The plugins must be the versions the run was recorded with.
void CheckSamePlugins(const Json& recorded, const Json& now) {
  for (const auto& r : recorded.is_array() ? recorded : Json::array()) {
    if (!r.is_object()) continue;
    const Json* match = nullptr;
    for (const auto& n : now)
      if (n["name"] == r.value("name", Json())) match = &n;
    if (!match || (*match)["version"] != r.value("version", Json()))
      throw ResumeError("cannot resume: the run used plugin " + r.value("name", Json()).dump() +
                        " version " + r.value("version", Json()).dump() + ", now " +
                        (match ? "version " + (*match)["version"].dump() : std::string("not used")) +
                        " (run the config again)");
  }
}

void CheckStepLimit(const Json& run, int limit) {
  const int last = static_cast<int>(run["steps"].size()) - 1;
  if (limit < 0 || limit > last) return;
  if (limit < last)
    throw ResumeError("cannot resume: the run recorded " + std::to_string(last) + " steps, more than " +
                      std::string(kResumableKey) + " = " + std::to_string(limit));
  if (run["status"] != "interrupted")
    throw ResumeError("cannot resume: the run already took its " + std::to_string(last) +
                      " steps; give a larger limit with --set " + kResumableKey + "=N");
}

}  // namespace

RunReport RunDocument(const Registry& registry, const Document& document,
                      const RunOptions& options) {
  Composition composition = Compose(registry, document);
  std::optional<OutputFolder> folder;
  if (!options.output_dir.empty()) folder.emplace(options.output_dir);
  RunReport report = Execute(registry, composition, folder ? &*folder : nullptr, options, nullptr);
  report.follower_words = FollowerWordsOf(composition);
  return report;
}

RunReport ResumeRun(const Registry& registry, const std::vector<std::string>& overrides,
                    const RunOptions& options) {
  std::error_code ec;
  if (options.output_dir.empty() || !std::filesystem::is_directory(options.output_dir, ec))
    throw ResumeError("cannot resume: there is no run in '" + options.output_dir + "' (not a folder)");
  // Locked first: no other run changes run.json while it is read.
  const OutputFolder folder(options.output_dir);
  const RecordedRun recorded = ReadRunToResume(folder.dir(), overrides);
  Composition composition = Compose(registry, recorded.document);
  CheckSamePlugins(recorded.run.value("plugins", Json()), composition.plugins);
  CheckStepLimit(recorded.run, composition.dynamics->StepLimit());
  RunReport report = Execute(registry, composition, &folder, options, &recorded.run["steps"]);
  report.follower_words = FollowerWordsOf(composition);
  return report;
}

}  // namespace gig
