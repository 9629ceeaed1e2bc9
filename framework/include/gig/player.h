// The Player interface: a decision maker controlling part of the state, whose
// best response may be made robust against anticipated follower actions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/attacker.h"
#include "gig/game.h"
#include "gig/solver.h"

namespace gig {

struct Response {
  std::shared_ptr<const Move> move;  // never null; an empty move = stay
  double value = 0.0;                // the player's optimal value (the SDP's α)
  SolveResult solve;                 // solver statistics (status, iterations, time)
  Json details = Json::object();     // player-specific facts worth recording
  // False when the response does not rest on the anticipated actions (e.g. a
  // recovery move): its value is no robust value and nothing is checked.
  bool robust = true;
};

class GIG_API Player : public PluginObject {
 public:
  ~Player() override;
  // The best response to `state`, robust against every action in
  // `anticipated` (empty: no anticipation). A solver failure is not thrown:
  // the response is "stay" and `solve.status` says why.
  virtual Response BestResponse(const State& state,
                                const std::vector<std::shared_ptr<const Action>>& anticipated,
                                Solver& solver) = 0;
  // The state as this player's program sees it once `response` is applied:
  // what an anticipated follower is asked about when the leader's worst case
  // is checked (Stackelberg scenario generation). The default is the true
  // state after the move; a player whose program is an approximation (the
  // MAS operator's linearised weights) returns that approximation.
  virtual std::unique_ptr<State> AnticipatedState(const State& state,
                                                  const Response& response) const;
  // The ids of the parts of the state this player may change (for the MAS
  // game: robot ids). The engine refuses two players that share a part and
  // tells the game which parts nobody controls. Empty: not declared.
  virtual std::vector<std::string> Controls() const;
  // The class of program BestResponse solves (a solver that does not solve
  // it is refused at composition). The default: conic.
  virtual ProgramClass BestResponseProgram() const { return ProgramClass::kConic; }
  // Whether BestResponse understands anticipated actions of that kind. The
  // default: a follower's actions (its action set).
  virtual bool Understands(Anticipation anticipation) const {
    return anticipation == Anticipation::kActionSet;
  }
};

}  // namespace gig
