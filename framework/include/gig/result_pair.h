// run.json and steps.csv are one result: run.json records steps.csv's size
// and FNV-1a checksum under "steps_csv" (run.json format_version 2). Readers
// of a result (gig plot, gig report, gig run --resume) refuse a pair whose
// steps.csv is not the one its run.json was written with.
#pragma once

#include <optional>
#include <string>

#include "gig/game.h"

namespace gig {

// The version of run.json's layout (see docs/config.md, "run.json versions").
// Version 7: a follower's action may remove robots: follower_action (and a
// compared follower's action) is then {links, robots} instead of a list of
// links (a link cut is recorded as before).
// Version 6: games inside games (a leader's or a game player's
// `details.subgame`, certificate entries per nested player with `node`).
// Version 5: the certificate's verdict (its threshold and each player's
// relative gain) and, for finite games with large tables, their digest in
// `model`; version 4 added the top-level `certificate`; versions 3 and 4 are
// read as well.
inline constexpr int kRunFormatVersion = 7;
inline constexpr int kOldestRunFormatVersion = 3;
inline bool IsReadableRunFormat(const Json& version) {
  return version.is_number_integer() && version.get<long long>() >= kOldestRunFormatVersion &&
         version.get<long long>() <= kRunFormatVersion;
}
inline constexpr const char* kStepsTableName = "steps.csv";

// {file: "steps.csv", bytes, fnv1a64} of a steps table.
GIG_API Json StepsTableRecord(const std::string& csv);

// What is wrong with the pair that the run.json at `run_json_path` (whose
// text is `run_json_text`) forms with the steps.csv beside it, naming both
// files; nullopt when they match, when there is no steps.csv beside it, or
// when the text is no run.json of a readable format_version (its reader says so).
GIG_API std::optional<std::string> ResultPairProblem(const std::string& run_json_path,
                                                     const std::string& run_json_text);

}  // namespace gig
