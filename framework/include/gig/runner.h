// Running a composed game from a document: compose, run the top game's
// dynamics, record, write. What `gig run` does, callable from tests.
#pragma once

#include <functional>
#include <string>

#include "gig/config.h"
#include "gig/recorder.h"
#include "gig/registry.h"

namespace gig {

struct RunOptions {
  std::string output_dir;  // "" = do not write files
  std::function<void(const Json& step)> on_step;  // progress, may be empty
  // Receives each of the composition's notes once, before the run starts;
  // empty: they go to stderr as "gig: note: ...".
  std::function<void(const std::string& note)> on_note;
};

struct RunReport {
  Json result;  // the run.json document
  RunOutcome outcome;
};

// Throws ConfigError/PluginError before anything is written when the
// document is bad. If the run itself throws, what was recorded so far is
// written with status "aborted" and an Error saying so (with the original
// message) is thrown; without an output folder the exception passes as is.
RunReport RunDocument(const Registry& registry, const Document& document,
                      const RunOptions& options);

}  // namespace gig
