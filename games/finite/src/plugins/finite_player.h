// The finite player (plugin "finite-player"): controls one player of the
// finite game (`player`, default: the player's own name).
//
// Alone, its best response is a pure best response to the others' current
// mixed strategies, the lowest action index among ties (or, with `favour:
// <player>`, the tie that is best for that player: a Stackelberg follower
// played in the top game). Its move sets its mixed strategy to that action
// (a ScalableMove: a convex step towards it). No solver is used.
//
// As a Stackelberg leader (anticipating a finite-follower), its response is
// the strong Stackelberg commitment against that follower by the multiple-LPs
// method (gig/finite/stackelberg_commitment.h), one LP per follower reply
// solved by the configured conic solver. In a game of more than two players
// the others keep their current mixed strategies while it commits
// (gig/finite/mixed_profile.h: ReduceToPair), so several leaders, each with
// its own follower, play Nash among themselves. It always solves the LPs of every
// reply of the follower, whichever of them the concept hands it (a reply
// outside a scenario working set may be the one worth inducing).
// Its value for gig verify (gig::CertifiableValue) is its expected payoff,
// or as a leader the follower's reply's value (finite_follower.h).
// response.value is the leader's commitment value; every LP's status is in
// details.lps; an LP ending neither usable nor infeasible makes the response
// a stay whose solve.status is that LP's status.
#pragma once

#include <memory>

#include "gig/finite/finite_game.h"
#include "gig/memory_estimate.h"
#include "gig/player.h"

namespace gig::finite {

class FinitePlayer : public Player, public StateControl, public MemoryEstimate, public CertifiableValue {
 public:
  FinitePlayer(std::shared_ptr<const FiniteGame> game, int player, int favour, bool leads = false)
      : game_(std::move(game)), player_(player), favour_(favour), leads_(leads) {}
  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override;
  // Conic (its commitment LPs); a follower's finite action set only.
  PlayerProperties Properties() const override { return {}; }
  std::vector<std::string> Controls() const override;
  // As a leader (its section anticipates a follower): one commitment LP
  // against the largest other player, while it is solved.
  MemoryPlan PlannedMemory() const override;
  // For gig verify: its expected payoff in `state`; after a finite-follower's
  // `reply`, that reply's value (the leader's payoff once it replied).
  double ValueAt(const State& state, const FollowerResponse* reply) const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  Response Alone(const FiniteState& state) const;
  Response Commit(const FiniteState& state, int follower, Solver& solver) const;
  std::shared_ptr<const Move> MoveTo(const FiniteState& state, const Eigen::VectorXd& to) const;

  std::shared_ptr<const FiniteGame> game_;
  int player_;
  int favour_;  // −1: ties go to the lowest index
  bool leads_;  // it anticipates a follower: it solves commitment LPs
};

// The index of game player `name`; a ConfigError at `key` of `params` naming
// the game's players when there is none.
int GamePlayerNamed(const Params& params, const std::string& key, const std::string& name,
                    const NamedGame& g);
// The game player a finite player plugin controls: its `player` key, or the
// game player named like it; a ConfigError at that key when there is none.
int GamePlayerOf(const CreateContext& ctx, const NamedGame& g);

}  // namespace gig::finite
