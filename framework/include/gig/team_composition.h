// Optional capability of a Game: the one player that controls what several
// players control. `gig designs` uses it for its "team" variant, which
// measures what the Nash game among the operators loses against a single
// operator with the same anticipation (the price of anarchy). A game that
// does not declare it has no team variant, and `gig designs` says so.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "gig/plugin_object.h"

namespace gig {

class GIG_API TeamComposition {
 public:
  virtual ~TeamComposition();
  // The section of one player (framework keys name, plugin, period and
  // anticipates included) that controls everything `players` control, from
  // their sections as run (every default filled in). Throws ConfigError
  // naming the key when they cannot be merged, e.g. different plugins or
  // anticipations.
  virtual nlohmann::ordered_json TeamPlayer(
      const std::vector<nlohmann::ordered_json>& players) const = 0;
};

}  // namespace gig
