#include "nash_rule.h"

#include <cmath>

namespace gig::mas {
namespace {

// `state` with every member's attack but member `skip`'s already done: its
// links jammed, its robots lost.
std::unique_ptr<State> WithOthersDone(const State& state, const std::vector<Attack>& parts,
                                      std::size_t skip) {
  std::unique_ptr<State> s = state.Clone();
  MasState& ms = AsMas(*s);
  for (std::size_t j = 0; j < parts.size(); ++j)
    if (j != skip) {
      ms.jammed().insert(parts[j].links.begin(), parts[j].links.end());
      ms.failed().insert(parts[j].robots.begin(), parts[j].robots.end());
    }
  return s;
}

}  // namespace

JointOutcome BestResponseDynamics(const Model& model, const std::vector<CoalitionMember>& members,
                                  const State& state, int max_rounds) {
  const std::size_t n = members.size();
  JointOutcome out;
  out.parts.assign(n, Attack{});
  std::vector<bool> acted(n, false);
  bool changed = true;
  while (changed && out.rounds < max_rounds) {
    ++out.rounds;
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const CoalitionMember& m = members[i];
      const std::unique_ptr<State> there = WithOthersDone(state, out.parts, i);
      const FollowerResponse reply = m.follower->BestResponse(*there);
      out.evaluations += reply.evaluations;
      Attack answer = AttackOf(reply.action.get(), m.plugin);
      if (!acted[i]) {  // its first answer: nothing to compare with
        acted[i] = true;
        out.parts[i] = std::move(answer);
        changed = true;
        continue;
      }
      if (answer == out.parts[i]) continue;
      const double now = m.evaluation->ValueAfter(*there, *MakeAction(model, out.parts[i]));
      ++out.evaluations;
      if (reply.value < now - kNashImprovement * std::max(1.0, std::abs(now))) {
        out.parts[i] = std::move(answer);
        changed = true;
      }
    }
  }
  out.converged = !changed;
  out.joint = JointAttackOf(out.parts);
  out.value = ValueOf(model, state, out.joint);
  ++out.evaluations;
  return out;
}

}  // namespace gig::mas
