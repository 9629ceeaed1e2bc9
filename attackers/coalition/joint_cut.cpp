#include "joint_cut.h"

#include <algorithm>

#include "gig/error.h"

namespace gig::mas {

Cut CutOf(const Action* action, const std::string& who) {
  if (!action) return {};
  auto* cut = dynamic_cast<const LinkCut*>(action);
  if (!cut)
    throw Error("attack-coalition: member '" + who +
                "' answered with an action that is not a set of links to cut");
  return cut->links();
}

Cut UnionOf(const std::vector<Cut>& parts) {
  Cut out;
  for (const Cut& c : parts) out.insert(out.end(), c.begin(), c.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Json DescribeCut(const Model& model, const Cut& links) {
  Json names = Json::array();
  for (int k : links) {
    const Link& l = model.links()[static_cast<std::size_t>(k)];
    names.push_back({model.robot_ids()[l.i], model.robot_ids()[l.j]});
  }
  return names;
}

std::shared_ptr<const LinkCut> MakeLinkCut(const Model& model, const Cut& links) {
  return std::make_shared<LinkCut>(links, DescribeCut(model, links));
}

std::vector<std::vector<Cut>> MemberActionCuts(const std::vector<CoalitionMember>& members,
                                               const State& state) {
  std::vector<std::vector<Cut>> sets;
  for (const CoalitionMember& m : members) {
    std::vector<Cut> cuts;
    for (const auto& a : m.actions->Actions(state)) cuts.push_back(CutOf(a.get(), m.plugin));
    sets.push_back(std::move(cuts));
  }
  return sets;
}

void ForEachJointAction(const std::vector<std::vector<Cut>>& action_sets,
                        const std::function<void(const std::vector<Cut>&)>& visit) {
  for (const auto& s : action_sets)
    if (s.empty()) return;  // an empty factor: an empty product
  const std::size_t n = action_sets.size();
  std::vector<std::size_t> at(n, 0);
  std::vector<Cut> parts(n);
  while (true) {
    for (std::size_t i = 0; i < n; ++i) parts[i] = action_sets[i][at[i]];
    visit(parts);
    std::size_t i = n;
    while (i > 0 && ++at[i - 1] == action_sets[i - 1].size()) at[--i] = 0;
    if (i == 0) return;
  }
}

double JointActionCount(const std::vector<std::vector<Cut>>& action_sets) {
  double count = 1.0;
  for (const auto& s : action_sets) count *= static_cast<double>(s.size());
  return count;
}

}  // namespace gig::mas
