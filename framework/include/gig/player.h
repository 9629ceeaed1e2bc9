// The Player role: a decision maker controlling part of the state, whose
// best response may be made robust against anticipated follower actions.
//
// A player declares what it needs through PlayerProperties and may offer
// optional capabilities (below), which the engine queries once at composition.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gig/follower.h"
#include "gig/game.h"
#include "gig/interface_version.h"
#include "gig/solver.h"

namespace gig {

struct Response {
  std::shared_ptr<const Move> move;  // null or an empty move: stay
  double value = 0.0;                // the player's optimal value (the SDP's α)
  SolveResult solve;                 // solver statistics (status, iterations, time)
  Json details = Json::object();     // player-specific facts worth recording
  // False when the response does not rest on the anticipated actions (e.g. a
  // recovery move): its value is no robust value and nothing is checked.
  bool robust = true;
};

// What a player declares; checked at composition against the solver and
// against what its subgame concept and follower offer.
struct PlayerProperties {
  ProgramClass program = ProgramClass::kConic;  // the class of program BestResponse solves
  bool anticipates_action_sets = true;          // understands a follower's actions
  bool anticipates_reactions = false;           // understands a follower's reaction

  bool Understands(Anticipation anticipation) const {
    return anticipation == Anticipation::kActionSet ? anticipates_action_sets
                                                    : anticipates_reactions;
  }
};

class GIG_API Player : public PluginObject {
 public:
  static constexpr const char* kKind = "player";
  static constexpr int kInterfaceVersion = interface_version::kPlayer;

  ~Player() override;
  virtual PlayerProperties Properties() const { return {}; }
  // The best response to `state`, robust against every action in
  // `anticipated` (empty: no anticipation). `solver` is of the family
  // Properties().program names (AsConic / AsNonlinear). A solver failure is
  // not thrown: the response is "stay" and `solve.status` says why.
  virtual Response BestResponse(const State& state,
                                const std::vector<std::shared_ptr<const Action>>& anticipated,
                                Solver& solver) = 0;
};

// Capability: the ids of the parts of the state this player may change (for
// the MAS game: robot ids). The engine refuses two players that share a part
// and tells the game (ControlNotes) which parts nobody controls.
class GIG_API StateControl {
 public:
  virtual ~StateControl();
  virtual std::vector<std::string> Controls() const = 0;
};

// Capability: the state as this player's program sees it once `response` is
// applied, when that is an approximation of the true state after the move
// (the MAS operator's linearised weights). A Stackelberg leader's worst case
// is checked there. Without it, the true state after the move is used.
class GIG_API AnticipationModel {
 public:
  virtual ~AnticipationModel();
  virtual std::unique_ptr<State> AnticipatedState(const State& state,
                                                  const Response& response) const = 0;
};

// Capability: what the certificate of a state (gig/certificate.h) asks of a
// player: its value where it stands and, when it has one, its best response
// in closed form. Without it the player is reported as not certified.
class GIG_API CertifiableValue {
 public:
  virtual ~CertifiableValue();
  // The player's value in `state`, on Response::value's scale, once its
  // follower has replied `reply` to that state (null: it anticipates
  // nothing): its own program's objective at "stay". `state` may be one its
  // AnticipationModel made (the MAS operator's linearised weights).
  virtual double ValueAt(const State& state, const FollowerResponse* reply) const = 0;
  // Its exact best response to `state` in closed form, anticipated as for
  // BestResponse; nullopt: the certificate solves it through its subgame.
  virtual std::optional<Response> ClosedFormResponse(
      const State& /*state*/,
      const std::vector<std::shared_ptr<const Action>>& /*anticipated*/) const {
    return std::nullopt;
  }
};

// Capability: what a player wants said once before the run (stderr and
// run.json "notes"), e.g. that it cannot move from its start, why, and what
// to change. Queried once at composition.
class GIG_API PlayerNotes {
 public:
  virtual ~PlayerNotes();
  virtual std::vector<std::string> Notes() const = 0;
};

// The state `model` anticipates, or (model null) the true state after the move.
std::unique_ptr<State> AnticipatedStateOf(const AnticipationModel* model, const State& state,
                                          const Response& response);

}  // namespace gig
