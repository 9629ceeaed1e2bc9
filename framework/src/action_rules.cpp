#include "gig/action_rules.h"

namespace gig {

ActionRules::~ActionRules() = default;

Json RecordedAction(const Game& game, const Action* action) {
  if (!action) return Json::array();
  if (const auto* rules = dynamic_cast<const ActionRules*>(&game)) return rules->RecordAction(*action);
  return action->ToJson();
}

std::optional<double> DeclaredRuleValue(const Game& game, const ActionDeclaration& declaration,
                                        const State& state, const Action* action) {
  // A follower's own rule is its own business: never recomputed.
  if (declaration.value_rule.empty() || !action) return std::nullopt;
  const auto* rules = dynamic_cast<const ActionRules*>(&game);
  if (!rules) return std::nullopt;
  return rules->ValueUnderRule(declaration.value_rule, state, *action);
}

}  // namespace gig
