#include "team_rule.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace gig::mas {

JointOutcome TeamWorstCase(const Model& model, const std::vector<CoalitionMember>& members,
                           const State& state) {
  std::map<Attack, double> valued;  // union -> λ₂ after it
  JointOutcome best;
  best.value = std::numeric_limits<double>::infinity();
  bool found = false;
  ForEachJointAction(MemberActionAttacks(members, state), [&](const std::vector<Attack>& parts) {
    Attack joint = JointAttackOf(parts);
    auto it = valued.find(joint);
    if (it == valued.end()) it = valued.emplace(joint, ValueOf(model, state, joint)).first;
    const double v = it->second;
    if (!found || v < best.value - 1e-12 * std::max(1.0, std::abs(best.value))) {
      found = true;
      best.parts = parts;
      best.joint = std::move(joint);
      best.value = v;
    }
  });
  if (!found) {  // some member has no action: the coalition does nothing
    best.parts.assign(members.size(), Attack{});
    best.value = ValueOf(model, state, Attack{});
    valued.emplace(Attack{}, best.value);
  }
  best.joint_actions = static_cast<long>(valued.size());
  best.evaluations = best.joint_actions;
  return best;
}

std::vector<Attack> DistinctJointAttacks(const std::vector<CoalitionMember>& members,
                                         const State& state) {
  std::set<Attack> seen;
  std::vector<Attack> out;
  ForEachJointAction(MemberActionAttacks(members, state), [&](const std::vector<Attack>& parts) {
    Attack joint = JointAttackOf(parts);
    if (seen.insert(joint).second) out.push_back(std::move(joint));
  });
  return out;
}

}  // namespace gig::mas
