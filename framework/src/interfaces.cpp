// Out-of-line destructors: the key functions that make the framework library
// the one home of each interface's vtable and type_info (see plugin_object.h).
#include "gig/attacker.h"
#include "gig/concept.h"
#include "gig/error.h"
#include "gig/event.h"
#include "gig/game.h"
#include "gig/player.h"
#include "gig/plugin_object.h"
#include "gig/reaction.h"
#include "gig/solver.h"

namespace gig {

std::unique_ptr<State> Player::AnticipatedState(const State& state,
                                                const Response& response) const {
  std::unique_ptr<State> next = state.Clone();
  if (response.move) response.move->ApplyTo(*next);
  return next;
}

const char* ToString(Anticipation anticipation) {
  switch (anticipation) {
    case Anticipation::kActionSet: return "its action set (anticipation: scenarios or enumerate)";
    case Anticipation::kReaction: return "its reaction (anticipation: reaction)";
  }
  return "unknown";
}

double Attacker::ValueAfter(const State&, const Action&) const {
  throw Error("this attacker cannot evaluate a given action (ValueAfter)");
}

PluginObject::~PluginObject() = default;
Error::~Error() = default;
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;
SolverError::~SolverError() = default;
State::~State() = default;
Move::~Move() = default;
Action::~Action() = default;
Game::~Game() = default;
Attacker::~Attacker() = default;
Player::~Player() = default;
Solver::~Solver() = default;
SubgameConcept::~SubgameConcept() = default;
RunObserver::~RunObserver() = default;
DynamicsConcept::~DynamicsConcept() = default;
ReactiveFollower::~ReactiveFollower() = default;
Event::~Event() = default;

std::vector<std::string> Player::Controls() const { return {}; }
std::shared_ptr<const Move> Move::Scaled(double) const { return nullptr; }
std::vector<std::string> Game::UncontrolledNotes(const std::vector<std::string>&) const {
  return {};
}

}  // namespace gig
