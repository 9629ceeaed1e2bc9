#include "team_rule.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace gig::mas {

JointOutcome TeamWorstCase(const Model& model, const std::vector<CoalitionMember>& members,
                           const State& state) {
  const ActionEvaluation& evaluation = *members.front().evaluation;
  std::map<Cut, double> valued;  // union -> λ₂ without it
  JointOutcome best;
  best.value = std::numeric_limits<double>::infinity();
  bool found = false;
  ForEachJointAction(MemberActionCuts(members, state), [&](const std::vector<Cut>& parts) {
    Cut links = UnionOf(parts);
    auto it = valued.find(links);
    if (it == valued.end())
      it = valued.emplace(links, evaluation.ValueAfter(state, *MakeLinkCut(model, links))).first;
    const double v = it->second;
    if (!found || v < best.value - 1e-12 * std::max(1.0, std::abs(best.value))) {
      found = true;
      best.parts = parts;
      best.links = std::move(links);
      best.value = v;
    }
  });
  if (!found) {  // some member has no action: the coalition cuts nothing
    best.parts.assign(members.size(), Cut{});
    best.value = evaluation.ValueAfter(state, *MakeLinkCut(model, {}));
    valued.emplace(Cut{}, best.value);
  }
  best.joint_actions = static_cast<long>(valued.size());
  best.evaluations = best.joint_actions;
  return best;
}

std::vector<Cut> DistinctJointCuts(const std::vector<CoalitionMember>& members,
                                   const State& state) {
  std::set<Cut> seen;
  std::vector<Cut> out;
  ForEachJointAction(MemberActionCuts(members, state), [&](const std::vector<Cut>& parts) {
    Cut links = UnionOf(parts);
    if (seen.insert(links).second) out.push_back(std::move(links));
  });
  return out;
}

}  // namespace gig::mas
