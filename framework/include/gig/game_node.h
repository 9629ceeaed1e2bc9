// Games inside games: a game node is a dynamics concept (e.g. nash) over its
// own players, composed in a slot of the tree (docs/architecture.md, "The
// composition tree"):
//   - a follower that is a game: a leader's `anticipates.follower` holds
//     {concept: nash, schedule: ..., players: [...]}; the leader's subgame
//     concept plays it once per candidate decision (gig/leader_decisions.h);
//   - a player that is a game: a `players[i]` entry holds
//     {name, concept: nash, players: [...]}; its response is its players'
//     play to the end of their dynamics, the rest of the state held fixed.
// Every node may name its own `solver:`, inherited downwards.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gig/concept.h"
#include "gig/solver.h"
#include "gig/state_perturbation.h"

namespace gig {

struct GameNode {
  std::string path;          // its key path, e.g. "game.players[0].anticipates.follower"
  std::string concept_name;  // the dynamics plugin, e.g. "nash"
  std::shared_ptr<DynamicsConcept> dynamics;
  std::vector<PlayerNode> players;
  std::shared_ptr<Solver> solver;  // what its players solve with (its own or inherited)
  // The game's perturbation of states (null: it offers none), for leaders
  // that evaluate more than one of this node's equilibria.
  const StatePerturbation* perturbation = nullptr;
};

// One play of a game node from a state: its dynamics run from a copy of
// `from`, with no realised events, to its end (a fixed point or its step
// limit).
struct SubgamePlay {
  std::unique_ptr<State> state;                    // where the play ended
  RunOutcome outcome;
  std::vector<std::shared_ptr<const Move>> moves;  // every move applied, in order
  // {steps, converged, solver_failures, players: [{name, value, status}]},
  // each player's last solved response.
  Json record = Json::object();
};

GIG_API SubgamePlay PlaySubgame(GameNode& node, const State& from);

// Moves applied one after another (a decision and the subgame's play after
// it). Its Size is the sum of theirs: never less than the change it makes.
class GIG_API SequenceMove : public Move {
 public:
  explicit SequenceMove(std::vector<std::shared_ptr<const Move>> moves)
      : moves_(std::move(moves)) {}
  void ApplyTo(State& state) const override;
  double Size() const override;
  Json ToJson() const override;  // the list of the moves' own descriptions

 private:
  std::vector<std::shared_ptr<const Move>> moves_;
};

// The player a game node is when it fills a player slot: its response plays
// the node from the state it is given (anticipating nothing itself: its
// players anticipate their own followers).
GIG_API std::shared_ptr<Player> GameAsPlayer(std::shared_ptr<GameNode> node);

// The parts of the state a game node's players control, each once.
std::vector<std::string> ControlledBy(const GameNode& node);

}  // namespace gig

namespace gig {

// Visits every solver a node of the tree below `players` holds of its own
// (PlayerNode::solver, GameNode::solver), e.g. to make each stoppable.
GIG_API void ForEachNestedSolver(std::vector<PlayerNode>& players,
                                 const std::function<void(std::shared_ptr<Solver>&)>& visit);

}  // namespace gig
