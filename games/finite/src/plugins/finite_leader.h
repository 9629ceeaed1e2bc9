// The finite leader (plugin "finite-leader"): game player `player` (default:
// the player's own name) as a Stackelberg leader whose follower is a game of
// other finite players, a node {concept: pure-nash, favour: <it>, players:
// [...]} (pure_nash_concept.h). Two ways to commit:
//   response: enumerate — its pure actions, in order, are its decisions
//     (gig::FiniteDecisions); after each the followers' pure-nash node
//     selects its equilibrium (optimistic or pessimistic for the leader, or
//     the first), and the stackelberg concept keeps the best (the first
//     among equals); an action after which they have no pure equilibrium
//     is never chosen;
//   response: plugin — its optimal mixed commitment (gig::SubgameDecision)
//     by one LP per pure profile of the followers
//     (gig/finite/followers_commitment.h), solved by the node's conic
//     solver; the node must select optimistically for this leader (the
//     pessimistic value need not attain its supremum over mixed
//     commitments: there is no best one to compute). The followers' node
//     is then played after the commitment, as after an enumerated decision.
// Its value (gig::CertifiableValue) is its expected payoff at a state. Alone
// (anticipating nothing), its best response is a pure best response, the
// lowest action among ties. Other game players keep their current mixed
// strategies throughout.
//
//   - name: L
//     plugin: finite-leader
//     anticipates:
//       concept: stackelberg
//       response: plugin
//       follower: {concept: pure-nash, favour: L, players: [{name: F1, plugin: finite-player}, ...]}
#pragma once

#include <memory>

#include "gig/finite/finite_game.h"
#include "gig/leader_decisions.h"
#include "gig/player.h"
#include "gig/subgame_decision.h"

namespace gig::finite {

class FiniteLeader : public Player,
                     public StateControl,
                     public FiniteDecisions,
                     public CertifiableValue,
                     public SubgameDecision {
 public:
  FiniteLeader(std::shared_ptr<const FiniteGame> game, int player)
      : game_(std::move(game)), player_(player) {}

  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override;
  PlayerProperties Properties() const override { return {}; }  // conic: its LPs
  std::vector<std::string> Controls() const override;

  std::vector<std::shared_ptr<const Move>> Decisions(const State& state) const override;
  double ValueAt(const State& state, const FollowerResponse* reply) const override;

  std::string Refuses(const GameNode& game) const override;
  bool Exact() const override { return true; }  // every profile's LP: a global optimum
  Response Decide(const GameNode& game, const State& state, Solver& solver) const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Move> MoveTo(const FiniteState& state, const Eigen::VectorXd& to) const;

  std::shared_ptr<const FiniteGame> game_;
  int player_;
};

}  // namespace gig::finite
