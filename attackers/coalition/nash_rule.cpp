#include "nash_rule.h"

#include <cmath>

namespace gig::mas {
namespace {

// `state` with every member's cut but member `skip`'s already jammed.
std::unique_ptr<State> WithOthersJammed(const State& state, const std::vector<Cut>& parts,
                                        std::size_t skip) {
  std::unique_ptr<State> s = state.Clone();
  MasState& ms = AsMas(*s);
  for (std::size_t j = 0; j < parts.size(); ++j)
    if (j != skip) ms.jammed().insert(parts[j].begin(), parts[j].end());
  return s;
}

}  // namespace

JointOutcome BestResponseDynamics(const Model& model, const std::vector<CoalitionMember>& members,
                                  const State& state, int max_rounds) {
  const std::size_t n = members.size();
  JointOutcome out;
  out.parts.assign(n, Cut{});
  std::vector<bool> acted(n, false);
  bool changed = true;
  while (changed && out.rounds < max_rounds) {
    ++out.rounds;
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const CoalitionMember& m = members[i];
      const std::unique_ptr<State> there = WithOthersJammed(state, out.parts, i);
      const FollowerResponse reply = m.follower->BestResponse(*there);
      out.evaluations += reply.evaluations;
      Cut answer = CutOf(reply.action.get(), m.plugin);
      if (!acted[i]) {  // its first answer: nothing to compare with
        acted[i] = true;
        out.parts[i] = std::move(answer);
        changed = true;
        continue;
      }
      if (answer == out.parts[i]) continue;
      const double now = m.evaluation->ValueAfter(*there, *MakeLinkCut(model, out.parts[i]));
      ++out.evaluations;
      if (reply.value < now - kNashImprovement * std::max(1.0, std::abs(now))) {
        out.parts[i] = std::move(answer);
        changed = true;
      }
    }
  }
  out.converged = !changed;
  out.links = UnionOf(out.parts);
  out.value = members.front().evaluation->ValueAfter(state, *MakeLinkCut(model, out.links));
  ++out.evaluations;
  return out;
}

}  // namespace gig::mas
