// Out-of-line destructors: the key functions that make the framework library
// the one home of each interface's vtable and type_info (see plugin_object.h).
// Also the small helpers that query the interfaces' capabilities.
#include "gig/attacker.h"
#include "gig/concept.h"
#include "gig/error.h"
#include "gig/event.h"
#include "gig/exploration.h"
#include "gig/follower.h"
#include "gig/follower_check.h"
#include "gig/follower_words.h"
#include "gig/game.h"
#include "gig/generator.h"
#include "gig/interface_version.h"
#include "gig/leader_decisions.h"
#include "gig/player.h"
#include "gig/plugin_object.h"
#include "gig/provider.h"
#include "gig/solver.h"
#include "gig/state_perturbation.h"
#include "gig/subgame_decision.h"
#include "gig/team_composition.h"

namespace gig {

const char* ToString(Anticipation anticipation) {
  switch (anticipation) {
    case Anticipation::kActionSet: return "its action set (anticipation: scenarios or enumerate)";
    case Anticipation::kReaction: return "its reaction (anticipation: reaction)";
  }
  return "unknown";
}

std::string Describe(const FollowerProperties& p) {
  std::string s;
  const auto add = [&s](const char* word) { s += (s.empty() ? "" : ", ") + std::string(word); };
  if (p.finite_actions) add("finite actions");
  if (p.reaction) add("reaction");
  add(p.minimises_leader_value ? "zero-sum" : "own objective");
  add(p.exact ? "exact" : "heuristic");
  // What it acts on, when not a jammer's links (whose text stays as it was).
  const ActionDeclaration& a = p.action;
  if (!a.items.empty() && a.items != std::vector<std::string>{"links"}) {
    std::string items;
    for (std::size_t k = 0; k < a.items.size(); ++k)
      items += (k == 0 ? "" : k + 1 == a.items.size() ? " and " : ", ") + a.items[k];
    s += ", acts on " + items;
  }
  if (!a.items.empty() && a.value_rule.empty()) add("its own value rule");
  if (!a.value_rule.empty() && a.value_rule != "remaining-network") s += ", value rule " + a.value_rule;
  return s;
}

FollowerNode ComposeFollower(std::shared_ptr<Follower> follower, const std::string& plugin) {
  FollowerNode node;
  node.properties = follower->Properties();
  node.action_set = dynamic_cast<const FiniteActionSet*>(follower.get());
  node.reaction = dynamic_cast<const ReactionFunction*>(follower.get());
  node.evaluation = dynamic_cast<const ActionEvaluation*>(follower.get());
  const auto disagree = [&](const char* property, bool declared, const char* capability) {
    throw PluginError("follower '" + plugin + "' declares " + property + " = " +
                      (declared ? "true" : "false") + " but " +
                      (declared ? "does not implement " : "implements ") + capability +
                      " (fix the plugin: its Properties() and its interfaces must agree)");
  };
  if (node.properties.finite_actions != (node.action_set != nullptr))
    disagree("finite_actions", node.properties.finite_actions, "gig::FiniteActionSet");
  if (node.properties.reaction != (node.reaction != nullptr))
    disagree("reaction", node.properties.reaction, "gig::ReactionFunction");
  node.follower = std::move(follower);
  return node;
}

PlayerNode ComposePlayer(std::string name, int period, std::shared_ptr<Player> player) {
  PlayerNode node;
  node.name = std::move(name);
  node.period = period;
  node.properties = player->Properties();
  node.control = dynamic_cast<const StateControl*>(player.get());
  node.anticipation_model = dynamic_cast<const AnticipationModel*>(player.get());
  node.certifiable = dynamic_cast<const CertifiableValue*>(player.get());
  node.finite_decisions = dynamic_cast<const FiniteDecisions*>(player.get());
  node.continuous_decisions = dynamic_cast<const ContinuousDecisions*>(player.get());
  node.player = std::move(player);
  return node;
}

std::unique_ptr<State> AnticipatedStateOf(const AnticipationModel* model, const State& state,
                                          const Response& response) {
  if (model) return model->AnticipatedState(state, response);
  std::unique_ptr<State> next = state.Clone();
  if (response.move) response.move->ApplyTo(*next);
  return next;
}

std::shared_ptr<const Move> ScaledOrStay(const std::shared_ptr<const Move>& move, double factor) {
  const auto* scalable = dynamic_cast<const ScalableMove*>(move.get());
  return scalable ? scalable->Scaled(factor) : nullptr;
}

GameLanguage Game::Language() const {
  GameLanguage l;
  l.value_symbol = ValueName();
  l.value_name = ValueName();
  l.follower_action = "action";
  l.follower_outcome = ValueName() + " after the assessed follower's best response";
  l.part = "part";
  return l;
}

PluginObject::~PluginObject() = default;
Error::~Error() = default;
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;
SolverError::~SolverError() = default;
State::~State() = default;
Move::~Move() = default;
ScalableMove::~ScalableMove() = default;
Action::~Action() = default;
Game::~Game() = default;
ControlNotes::~ControlNotes() = default;
Follower::~Follower() = default;
FiniteActionSet::~FiniteActionSet() = default;
ReactionFunction::~ReactionFunction() = default;
ActionEvaluation::~ActionEvaluation() = default;
Attacker::~Attacker() = default;
Player::~Player() = default;
StateControl::~StateControl() = default;
AnticipationModel::~AnticipationModel() = default;
CertifiableValue::~CertifiableValue() = default;
StateFromRecord::~StateFromRecord() = default;
Solver::~Solver() = default;
ConicSolver::~ConicSolver() = default;
NonlinearSolver::~NonlinearSolver() = default;
SubgameConcept::~SubgameConcept() = default;
RunObserver::~RunObserver() = default;
DynamicsConcept::~DynamicsConcept() = default;
Event::~Event() = default;
PlayerNotes::~PlayerNotes() = default;
FollowerCheck::~FollowerCheck() = default;
TeamComposition::~TeamComposition() = default;
Exploration::~Exploration() = default;
Generator::~Generator() = default;
GenerationNotes::~GenerationNotes() = default;
FollowerOutcomeWords::~FollowerOutcomeWords() = default;
PluginProvider::~PluginProvider() = default;
FiniteDecisions::~FiniteDecisions() = default;
ContinuousDecisions::~ContinuousDecisions() = default;
StatePerturbation::~StatePerturbation() = default;
SubgameDecision::~SubgameDecision() = default;

}  // namespace gig
