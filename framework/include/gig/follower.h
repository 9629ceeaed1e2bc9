// The Follower role: a player whose best response to a state a leader
// anticipates (Stackelberg) and that the recorder can assess at every step.
//
// A follower says what it is through FollowerProperties, and what it offers a
// leader through optional capability interfaces (below) that the engine
// queries once, at composition:
//   - FiniteActionSet: its actions can be listed (a leader enumerates them or
//     generates scenarios from them);
//   - ReactionFunction: its best response as a function of the leader's
//     decision (a continuous follower, e.g. a Stackelberg firm);
//   - ActionEvaluation: the game's value after a given action (warm starts).
// An attacker (gig/attacker.h) is a follower that declares that it minimises
// the leader's value and lists its actions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/interface_version.h"

namespace gig {

// What a follower's actions are made of and how the value it reports follows
// from the state and its action: declared, so that the framework, the kits,
// the recorder, `gig verify` and the bridges use the declaration instead of
// guessing from an action's C++ type or recomputing a value under a rule the
// follower never chose. The game names its items and rules (the MAS game:
// gig/mas/attack.h: items "links" and "robots", rule "remaining-network").
struct ActionDeclaration {
  std::vector<std::string> items;  // what an action holds, e.g. {"links"}; empty: the game's own kind
  std::string value_rule;          // empty: the follower's own value, never recomputed
};

// What a follower declares about itself; checked against the capability
// interfaces it implements and against what its leader needs at composition.
struct FollowerProperties {
  bool finite_actions = false;          // implements FiniteActionSet
  bool reaction = false;                // implements ReactionFunction
  bool minimises_leader_value = false;  // zero-sum with its leader (an adversary)
  bool exact = false;                   // BestResponse is a true optimum, not a heuristic
  ActionDeclaration action;             // what its actions are, how its value is computed
};

// One line for messages and `gig plugins`, e.g. "finite actions, zero-sum, exact".
std::string Describe(const FollowerProperties& properties);

struct FollowerResponse {
  std::shared_ptr<const Action> action;  // null: the follower does nothing
  // The value the follower's response leaves, on its leader's scale (what the
  // leader's Response::value bounds): λ₂ after the cut for the MAS game; the
  // leader's expected payoff for a finite game; the price for a market.
  double value = 0.0;
  long evaluations = 0;  // work done, in the follower's own unit (jamming: eigen-solves)
  Json details;          // follower-specific figures, recorded per step (null: none)
};

class GIG_API Follower : public PluginObject {
 public:
  static constexpr const char* kKind = "follower";
  static constexpr int kInterfaceVersion = interface_version::kFollower;

  ~Follower() override;
  virtual FollowerProperties Properties() const = 0;
  // The follower's best response to `state`.
  virtual FollowerResponse BestResponse(const State& state) const = 0;
};

// Capability: every action the follower may take in a state.
class GIG_API FiniteActionSet {
 public:
  virtual ~FiniteActionSet();
  virtual std::vector<std::shared_ptr<const Action>> Actions(const State& state) const = 0;
};

// Capability: the follower's reaction to whatever its leader does, the rest
// of `state` held fixed, as an Action of its game family that the family's
// leader understands (e.g. the follower's first-order condition to embed in
// the leader's program).
class GIG_API ReactionFunction {
 public:
  virtual ~ReactionFunction();
  virtual std::shared_ptr<const Action> Reaction(const State& state) const = 0;
};

// Capability: the game's value in `state` after `action`. Lets a Stackelberg
// leader keep the actions that bind at its optimum as next step's warm start.
class GIG_API ActionEvaluation {
 public:
  virtual ~ActionEvaluation();
  virtual double ValueAfter(const State& state, const Action& action) const = 0;
};

// How a leader takes its follower into account: against the follower's
// action set (all at once or as scenarios) or through its reaction. Leaders,
// followers and subgame concepts declare which they support, so that a
// mismatch is a config error at composition.
enum class Anticipation { kActionSet, kReaction };
// "its action set (anticipation: scenarios or enumerate)", "its reaction
// (anticipation: reaction)": the stackelberg concept's names for them.
const char* ToString(Anticipation anticipation);

// A follower as composed: the object, what it declared and its capabilities,
// queried once (null: not offered).
struct FollowerNode {
  std::shared_ptr<Follower> follower;
  FollowerProperties properties;
  const FiniteActionSet* action_set = nullptr;
  const ReactionFunction* reaction = nullptr;
  const ActionEvaluation* evaluation = nullptr;

  bool Offers(Anticipation anticipation) const {
    return anticipation == Anticipation::kActionSet ? action_set != nullptr : reaction != nullptr;
  }
};

// Queries `follower`'s capabilities and checks them against its declared
// properties; throws PluginError naming `plugin` when they disagree.
FollowerNode ComposeFollower(std::shared_ptr<Follower> follower, const std::string& plugin);

}  // namespace gig
