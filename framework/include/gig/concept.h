// Solution concepts: how a (sub)game is solved.
//  - a SubgameConcept gives one player's response in its subgame against the
//    follower it anticipates (Stackelberg);
//  - a DynamicsConcept runs the top game among players (Nash best-response
//    dynamics), each player's response coming from its own subgame.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gig/event.h"
#include "gig/follower.h"
#include "gig/interface_version.h"
#include "gig/player.h"

namespace gig {

struct PlayerNode;
struct GameNode;
class FiniteDecisions;
class ContinuousDecisions;

class GIG_API SubgameConcept : public PluginObject {
 public:
  static constexpr const char* kKind = "concept";
  static constexpr int kInterfaceVersion = interface_version::kConcept;

  ~SubgameConcept() override;
  // The response of `leader`'s player in its subgame (leader.follower empty:
  // it anticipates nothing).
  virtual Response Respond(const PlayerNode& leader, const State& state, Solver& solver) = 0;
  // How this concept anticipates a follower (nothing: it does not, or it
  // declares nothing); checked against leader and follower at composition.
  virtual std::optional<Anticipation> Uses() const { return std::nullopt; }
  // Whether it can lead a follower that is a game (PlayerNode::follower_game);
  // composition refuses such a follower otherwise.
  virtual bool LeadsGames() const { return false; }
};

// One player of the top game with its subgame, its declared properties and
// its capabilities, queried once at composition (null: not offered).
struct PlayerNode {
  std::string name;
  int period = 1;
  std::shared_ptr<Player> player;
  PlayerProperties properties;
  const StateControl* control = nullptr;
  const AnticipationModel* anticipation_model = nullptr;
  const CertifiableValue* certifiable = nullptr;
  std::shared_ptr<SubgameConcept> subgame;  // how its response is computed
  std::optional<FollowerNode> follower;     // empty: anticipates nothing, or a game
  // The follower when it is a game (gig/game_node.h): the player leads it
  // through its decisions (gig/leader_decisions.h). Null: no such follower.
  std::shared_ptr<GameNode> follower_game;
  // The game this player is, when its slot holds a game node (its player is
  // then gig::GameAsPlayer of it). Null: a plugin's player.
  std::shared_ptr<GameNode> as_game;
  const FiniteDecisions* finite_decisions = nullptr;
  const ContinuousDecisions* continuous_decisions = nullptr;
  // Its own solver, when its node names one other than its game's (the
  // engine hands it to the subgame concept). Null: the one its game passes.
  std::shared_ptr<Solver> solver;

  const Follower* follower_object() const { return follower ? follower->follower.get() : nullptr; }
};

// Queries `player`'s capabilities into a node.
PlayerNode ComposePlayer(std::string name, int period, std::shared_ptr<Player> player);

// One player's update within a step, as recorded.
struct MoveRecord {
  std::string player;
  Response response;
  bool skipped = false;  // nothing changed since its last update: not solved
  // What a step safeguard decided about the move (null: no safeguard ran),
  // e.g. {robust_before, robust_after, halvings, outcome}.
  Json safeguard;
};

// Receives the run as it goes (the recorder, a progress display).
class GIG_API RunObserver {
 public:
  virtual ~RunObserver();
  virtual void OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) = 0;
};

struct RunOutcome {
  int steps = 0;             // steps taken
  bool converged = false;    // stopped at a fixed point (not at max_steps)
  int solver_failures = 0;   // updates whose solver status was not usable
};

class GIG_API DynamicsConcept : public PluginObject {
 public:
  static constexpr const char* kKind = "concept";
  static constexpr int kInterfaceVersion = interface_version::kConcept;

  ~DynamicsConcept() override;
  // Runs the top game from `state`. `events` are the realised events: the
  // dynamics applies them at every step and phase and does not stop at a
  // fixed point while one is pending.
  virtual RunOutcome Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                         const EventSchedule& events, RunObserver& observer) = 0;
  // The most steps a run takes (−1: no fixed limit); events starting later
  // are config errors.
  virtual int StepLimit() const { return -1; }
};

}  // namespace gig
