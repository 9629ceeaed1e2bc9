#include "gig/runner.h"

#include <chrono>
#include <iostream>

#include "gig/engine.h"
#include "gig/error.h"

namespace gig {

RunReport RunDocument(const Registry& registry, const Document& document,
                      const RunOptions& options) {
  Composition composition = Compose(registry, document);
  RunRecorder recorder(composition);
  recorder.on_step = options.on_step;
  std::unique_ptr<State> state = composition.game->InitialState();
  for (const std::string& note : composition.notes) {
    if (options.on_note)
      options.on_note(note);
    else
      std::cerr << "gig: note: " << note << "\n";
  }

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  RunReport report;
  try {
    report.outcome = composition.dynamics->Run(composition.players, *state, *composition.solver,
                                               recorder);
  } catch (const std::exception& e) {
    if (options.output_dir.empty()) throw;
    recorder.Write(options.output_dir, recorder.Result(report.outcome, elapsed(), "aborted"));
    throw Error(std::string(e.what()) + " (the " + std::to_string(recorder.steps().size()) +
                " steps recorded so far are in " + options.output_dir +
                "/run.json, status \"aborted\")");
  }
  const std::string status = report.outcome.solver_failures > 0 ? "solver-failures"
                             : report.outcome.converged         ? "converged"
                                                                : "step-limit";
  report.result = recorder.Result(report.outcome, elapsed(), status);
  if (!options.output_dir.empty()) recorder.Write(options.output_dir, report.result);
  return report;
}

}  // namespace gig
