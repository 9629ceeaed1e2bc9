// The rules every move of a game must keep, whoever computed it: a solver's
// move, a Python player's, an out-of-tree plugin's. A game states them once
// (the capability MoveRules); the engine wraps every player of such a game so
// that each response is checked before anything uses it. A move that breaks
// a rule is refused: the player stays, and its solve is recorded as failed
// with the rule it broke (docs/architecture.md, "Move rules").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/player.h"
#include "gig/plugin_object.h"

namespace gig {

// Capability of a Game.
class GIG_API MoveRules {
 public:
  virtual ~MoveRules();
  // Empty when `move`, made by the player whose config (every default filled
  // in) is `player_config` and who controls `controls`, keeps every rule in
  // `before`; else what it breaks, in the game's words ("robots ugv.1 and
  // ugv.2 end 0.04 apart, below their minimum distance 1").
  virtual std::string MoveViolation(const State& before, const Move& move,
                                    const Json& player_config,
                                    const std::vector<std::string>& controls) const = 0;
};

// `player` with every response checked against `rules` (which must outlive
// it, as the game does): a refused move becomes "stay" with status failed and
// the reason as the solver message. Properties are the player's own.
std::shared_ptr<Player> WithMoveRules(std::shared_ptr<Player> player, const MoveRules& rules,
                                      Json player_config, std::vector<std::string> controls);

}  // namespace gig
