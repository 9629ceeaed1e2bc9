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

#include "gig/attacker.h"
#include "gig/event.h"
#include "gig/player.h"

namespace gig {

class GIG_API SubgameConcept : public PluginObject {
 public:
  ~SubgameConcept() override;
  // `follower` may be null (the player anticipates nothing).
  virtual Response Respond(Player& leader, const Attacker* follower, const State& state,
                           Solver& solver) = 0;
  // How this concept anticipates a follower (nothing: it does not, or it
  // declares nothing); checked against leader and follower at composition.
  virtual std::optional<Anticipation> Uses() const { return std::nullopt; }
};

// One player of the top game with its subgame.
struct PlayerNode {
  std::string name;
  int period = 1;
  std::shared_ptr<Player> player;
  std::shared_ptr<SubgameConcept> subgame;  // how its response is computed
  std::shared_ptr<Attacker> follower;       // null: anticipates nothing
};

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
  ~DynamicsConcept() override;
  virtual RunOutcome Run(std::vector<PlayerNode>& players, State& state, Solver& solver,
                         RunObserver& observer) = 0;
  // The most steps a run takes (−1: no fixed limit); events starting later
  // are config errors.
  virtual int StepLimit() const { return -1; }
  // The realised events; a dynamics applies them with ApplyEvents at every
  // step and does not stop at a fixed point while EventsPending.
  void SetEvents(std::vector<ScheduledEvent> events) { events_ = std::move(events); }

 protected:
  void ApplyEvents(int step, EventPhase phase, State& state) const {
    for (const auto& e : events_) e.event->Apply(step, phase, state);
  }
  bool EventsPending(int step) const {
    for (const auto& e : events_)
      if (e.window.PendingAfter(step)) return true;
    return false;
  }
  std::vector<ScheduledEvent> events_;
};

}  // namespace gig
