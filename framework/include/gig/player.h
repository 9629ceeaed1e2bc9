// The Player interface: a decision maker controlling part of the state, whose
// best response may be made robust against anticipated follower actions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/solver.h"

namespace gig {

struct Response {
  std::shared_ptr<const Move> move;  // never null; an empty move = stay
  double value = 0.0;                // the player's optimal value (the SDP's α)
  SolveResult solve;                 // solver statistics (status, iterations, time)
  Json details = Json::object();     // player-specific facts worth recording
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
  // The ids of the parts of the state this player may change (for the MAS
  // game: robot ids). The engine refuses two players that share a part and
  // tells the game which parts nobody controls. Empty: not declared.
  virtual std::vector<std::string> Controls() const;
};

}  // namespace gig
