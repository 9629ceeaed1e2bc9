// The Game interface: a game family's model. It owns what is fixed during a
// run (for the MAS game: layers, links, weight function) and makes the initial
// State; States are mutable values that players' Moves change.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "gig/interface_version.h"
#include "gig/plugin_object.h"
#include "gig/program_class.h"

namespace gig {

using Json = nlohmann::ordered_json;

class GIG_API State {
 public:
  virtual ~State();
  virtual std::unique_ptr<State> Clone() const = 0;
  // Largest change of any coordinate between two states (∞-norm), used by
  // solution concepts to detect a fixed point.
  virtual double DistanceTo(const State& other) const = 0;
};

// A player's decision, applicable to any state (so that simultaneous updates
// can be merged): it changes only what its player controls.
class GIG_API Move {
 public:
  virtual ~Move();
  virtual void ApplyTo(State& state) const = 0;
  virtual double Size() const = 0;  // ∞-norm of the change
  virtual Json ToJson() const = 0;
};

// Capability of a Move: the same move scaled by `factor` in [0, 1] (a
// shorter step in the same direction; 0: stay). Used by the step safeguard.
class GIG_API ScalableMove {
 public:
  virtual ~ScalableMove();
  virtual std::shared_ptr<const Move> Scaled(double factor) const = 0;
};

// `move` scaled by `factor` when it is a ScalableMove, else null (stay).
std::shared_ptr<const Move> ScaledOrStay(const std::shared_ptr<const Move>& move, double factor);

// A follower's action, e.g. a set of links to jam or a firm's reaction.
class GIG_API Action {
 public:
  virtual ~Action();
  virtual Json ToJson() const = 0;
};

// What a game declares about itself.
struct GameProperties {
  // The class of program its players' best responses solve: the default
  // solver is the default of that family.
  ProgramClass programs = ProgramClass::kConic;
};

// How a game's results speak its language: recorded in run.json ("language")
// and used by `gig run`, `gig plot` and `gig report`. Every text is plain.
struct GameLanguage {
  std::string value_symbol;   // the value as a symbol, "λ₂"
  std::string value_name;     // and in words, "algebraic connectivity"
  std::string follower_action;  // what a follower's action is called, "cut"
  // What follower_value is, as the summary says it after "final ": "lambda2
  // under the worst anticipated attack", "price after the follower's reaction".
  std::string follower_outcome;
  std::string part;           // a part of the state a player controls, "robot"
};

class GIG_API Game : public PluginObject {
 public:
  static constexpr const char* kKind = "game";
  static constexpr int kInterfaceVersion = interface_version::kGame;

  ~Game() override;
  virtual GameProperties Properties() const { return {}; }
  // The default: the value's name as its symbol and word, "action", "part".
  virtual GameLanguage Language() const;
  virtual std::unique_ptr<State> InitialState() const = 0;
  // What is recorded of a state at every step (for the MAS game: positions of
  // all robots and the true λ₂).
  virtual Json Describe(const State& state) const = 0;
  // The static part of the model, recorded once (robot ids, links, ...).
  virtual Json DescribeModel() const = 0;
  // Named numbers of a state for the step table (steps.csv), e.g. "uav.1.x".
  virtual std::vector<std::pair<std::string, double>> Columns(const State& state) const = 0;
  // The common objective's name and value (λ₂ for the MAS game).
  virtual std::string ValueName() const = 0;
  virtual double Value(const State& state) const = 0;
};

// Capability of a Game: notes about the parts of the state no player
// controls, given the ids every player declared (StateControl), e.g. "layer
// relay: no player controls it; its 4 robots stay fixed". Said once at the
// start of a run.
class GIG_API ControlNotes {
 public:
  virtual ~ControlNotes();
  virtual std::vector<std::string> UncontrolledNotes(
      const std::vector<std::string>& controlled) const = 0;
};

// Capability of a Game: the state a recorded step describes (what Describe
// wrote, read back), so that a recorded run can be certified. The record is
// untrusted: a ConfigError names the key path below `path` (e.g.
// "steps[70].positions[2][0]") and what is wrong.
class GIG_API StateFromRecord {
 public:
  virtual ~StateFromRecord();
  virtual std::unique_ptr<State> RestoreState(const Json& record, const std::string& path) const = 0;
};

}  // namespace gig
