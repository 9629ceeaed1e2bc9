// Running a composed game from a document: compose, run the top game's
// dynamics, record, write. What `gig run` does, callable from tests.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gig/config.h"
#include "gig/recorder.h"
#include "gig/registry.h"
#include "gig/stopping.h"

namespace gig {

struct RunOptions {
  std::string output_dir;  // "" = do not write files
  std::function<void(const Json& step)> on_step;  // progress, may be empty
  // Receives each of the composition's notes once, before the run starts;
  // empty: they go to stderr as "gig: note: ...".
  std::function<void(const std::string& note)> on_note;
  // Told the dynamics' step limit (−1: none) once the game is composed.
  std::function<void(int step_limit)> on_step_limit;
  // Told the game's language (its value's symbol, ...) once it is composed.
  std::function<void(const GameLanguage& language)> on_language;
  // Set (to a signal number) to stop the run: it stops before its next solve
  // or after the step under way, whichever comes first, and writes what it
  // recorded with status "interrupted". Null: the run is never stopped.
  const StopFlag* stop = nullptr;
};

struct RunReport {
  Json result;  // the run.json document
  RunOutcome outcome;
  int stopped_by = 0;  // the signal number when the run was interrupted
  // The assessed follower's own words for its value (gig/follower_words.h),
  // e.g. "expected under random link failures (p = 0.1)"; "" when it has
  // none. Not in run.json: `gig run` says them in its summary.
  std::string follower_words;
};

// Throws ConfigError/PluginError before anything is written when the
// document is bad, and OutputError (also before anything is solved) when the
// output folder cannot be used or another run holds it. If the run itself
// throws, what was recorded so far is written with status "aborted" and an
// Error saying so (with the original message) is thrown; without an output
// folder the exception passes as is. A write that fails throws Error.
RunReport RunDocument(const Registry& registry, const Document& document,
                      const RunOptions& options);

// Continues the run recorded in options.output_dir (see resume.h), with
// `overrides` (only the step limit) applied to its config as run. Throws
// ResumeError when it cannot, before anything is written.
RunReport ResumeRun(const Registry& registry, const std::vector<std::string>& overrides,
                    const RunOptions& options);

}  // namespace gig
