// Capability of a Game: what its followers' actions are made of and the
// value rules they may declare (FollowerProperties::action, follower.h), so
// that game-neutral code records an action by its typed items and revalues a
// follower's reply only under the rule that follower declared:
//   - the recorder writes run.json's follower_action through RecordAction;
//   - `gig verify` recomputes a reply's value under the declared rule and
//     refuses to certify a follower whose reported value disagrees; a
//     follower whose rule is its own ("") is never recomputed.
// The MAS game: items "links" and "robots", rule "remaining-network"
// (gig/mas/attack.h).
#pragma once

#include <optional>
#include <string>

#include "gig/follower.h"
#include "gig/game.h"

namespace gig {

class GIG_API ActionRules {
 public:
  virtual ~ActionRules();
  // `action` as run.json records it (steps[].follower_action).
  virtual Json RecordAction(const Action& action) const = 0;
  // The value rule `rule` gives `state` after `action`, on the leader's
  // scale; nullopt when the game has no rule of that name or the action is
  // not one the rule values.
  virtual std::optional<double> ValueUnderRule(const std::string& rule, const State& state,
                                               const Action& action) const = 0;
};

// What run.json records of `action` in `game`: the game's RecordAction when
// it offers ActionRules, else the action's own ToJson; null action: [].
GIG_API Json RecordedAction(const Game& game, const Action* action);

// The value of `reply`'s action under `declaration`'s rule in `state`, when
// the game can compute it (its ActionRules know the rule); nullopt when the
// rule is the follower's own (""), the game has no such rule, or there is no
// action.
GIG_API std::optional<double> DeclaredRuleValue(const Game& game, const ActionDeclaration& declaration,
                                                const State& state, const Action* action);

}  // namespace gig
