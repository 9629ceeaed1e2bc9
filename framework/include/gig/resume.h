// Continuing a run that stopped early (`gig run --resume DIR`): a run that
// was interrupted (status "interrupted") or reached its step limit
// ("step-limit", given a larger limit) goes on from its last recorded step.
//
// The state after a step is more than the positions recorded: the dynamics'
// memory (players' last moves, the fixed-point history), scenario
// generation's warm start, events' choices and random draws. To continue
// exactly, the run is rebuilt by taking its recorded steps again from its
// config as run, and every step taken again must equal the recorded one
// (timings aside); a run whose steps come out differently (other plugin
// versions, another solver build) is refused instead of being continued into
// a different result. Taking the steps again costs what they cost the first
// time; the recorded steps are kept as they were (with their timings).
#pragma once

#include <string>
#include <vector>

#include "gig/config.h"
#include "gig/error.h"
#include "gig/game.h"

namespace gig {

// The run cannot be resumed (exit status 2; nothing is written).
class GIG_API ResumeError : public Error {
 public:
  using Error::Error;
  ~ResumeError() override;
};

// The only key a resumed run may change, with --set: the step limit.
inline constexpr const char* kResumableKey = "game.schedule.max_steps";

struct RecordedRun {
  Json run;           // DIR/run.json
  Document document;  // its config as run, with the overrides applied
};

// Reads DIR/run.json for resuming: a gig run result of this format_version
// whose status is "interrupted" or "step-limit" (or "solver-failures"
// without convergence), its steps numbered 0, 1, ..., paired with the
// steps.csv beside it. `overrides` (key=value) may only set kResumableKey.
// Throws ResumeError.
GIG_API RecordedRun ReadRunToResume(const std::string& dir,
                                    const std::vector<std::string>& overrides);

}  // namespace gig
