// Three designs of one game, run side by side (`gig designs CONFIG`):
//   secure  the config as given;
//   naive   the same players anticipating nothing (`anticipates: none`);
//   team    one player controlling what all the players control, with the
//           same anticipation, solver and schedule (the game's
//           TeamComposition; absent when the game has none).
// Every variant is assessed by the same exact follower: the config's
// `assess`, else the first follower a player anticipates. From the final
// values (no attack) and the final assessed values (under the attack):
//   price of anarchy   = team value under attack / secure value under attack
//   price of security  = naive value without attack − secure value without attack
//   value of security  = secure value under attack − naive value under attack
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gig/config.h"
#include "gig/registry.h"
#include "gig/runner.h"

namespace gig {

inline constexpr int kDesignsFormatVersion = 1;

struct DesignVariant {
  std::string name;  // "secure", "naive" or "team"
  Document document;
};

struct DesignDocuments {
  std::vector<DesignVariant> variants;  // secure, naive and, when possible, team
  std::string team_unavailable;         // why there is no team variant ("" when there is)
  Json assess;                          // the follower every variant is assessed by
};

// Builds the variants' documents from `document` (composed once to check it
// and to fill in every default). Throws ConfigError when the document is bad
// or names no exact follower to assess the designs by.
DesignDocuments MakeDesignDocuments(const Registry& registry, const Document& document);

struct DesignsOptions {
  std::string output_dir;  // "": nothing written; else DIR/<variant>/ and DIR/designs.json
  RunOptions run;          // passed to each variant's run (its output_dir is replaced)
  // Told each variant's name before it runs.
  std::function<void(const std::string& variant)> on_variant;
};

struct DesignsReport {
  Json result;  // the designs.json document
  bool complete = true;  // every variant ran to the end without solver failures
  int stopped_by = 0;    // the signal number when a variant was interrupted
};

// Runs the variants one after another and compares them. Throws as
// RunDocument does for a bad document or output folder.
DesignsReport RunDesigns(const Registry& registry, const Document& document,
                         const DesignsOptions& options);

}  // namespace gig
