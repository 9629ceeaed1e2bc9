#include "joint_cut.h"

#include <algorithm>

#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"

namespace gig::mas {
namespace {

std::vector<int> Sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

Attack AttackOf(const Action* action, const std::string& who) {
  if (!action) return {};
  auto* attack = dynamic_cast<const NetworkAttack*>(action);
  if (!attack)
    throw Error("attack-coalition: member '" + who +
                "' answered with an action that is no attack on the network (links to cut, "
                "robots to remove)");
  return Attack{attack->links(), attack->robots()};
}

Cut UnionOf(const std::vector<Cut>& parts) {
  Cut out;
  for (const Cut& c : parts) out.insert(out.end(), c.begin(), c.end());
  return Sorted(std::move(out));
}

Attack JointAttackOf(const std::vector<Attack>& parts) {
  Attack out;
  for (const Attack& a : parts) {
    out.links.insert(out.links.end(), a.links.begin(), a.links.end());
    out.robots.insert(out.robots.end(), a.robots.begin(), a.robots.end());
  }
  out.links = Sorted(std::move(out.links));
  out.robots = Sorted(std::move(out.robots));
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

Json DescribeAttack(const Model& model, const Attack& attack) {
  if (attack.robots.empty()) return DescribeCut(model, attack.links);
  Json robots = Json::array();
  for (int r : attack.robots) robots.push_back(model.robot_ids()[static_cast<std::size_t>(r)]);
  return Json{{"links", DescribeCut(model, attack.links)}, {"robots", robots}};
}

std::shared_ptr<const LinkCut> MakeLinkCut(const Model& model, const Cut& links) {
  return std::make_shared<LinkCut>(links, DescribeCut(model, links));
}

std::shared_ptr<const NetworkAttack> MakeAction(const Model& model, const Attack& attack) {
  if (attack.robots.empty()) return MakeLinkCut(model, attack.links);
  return std::make_shared<NetworkAttack>(attack.links, attack.robots, DescribeAttack(model, attack));
}

double ValueOf(const Model& model, const State& state, const Attack& attack) {
  return Lambda2AfterAttack(model, StateNetwork(model, AsMas(state)), attack.links, attack.robots);
}

std::vector<std::vector<Attack>> MemberActionAttacks(const std::vector<CoalitionMember>& members,
                                                     const State& state) {
  std::vector<std::vector<Attack>> sets;
  for (const CoalitionMember& m : members) {
    std::vector<Attack> attacks;
    for (const auto& a : m.actions->Actions(state)) attacks.push_back(AttackOf(a.get(), m.plugin));
    sets.push_back(std::move(attacks));
  }
  return sets;
}

void ForEachJointAction(const std::vector<std::vector<Attack>>& action_sets,
                        const std::function<void(const std::vector<Attack>&)>& visit) {
  for (const auto& s : action_sets)
    if (s.empty()) return;  // an empty factor: an empty product
  const std::size_t n = action_sets.size();
  std::vector<std::size_t> at(n, 0);
  std::vector<Attack> parts(n);
  while (true) {
    for (std::size_t i = 0; i < n; ++i) parts[i] = action_sets[i][at[i]];
    visit(parts);
    std::size_t i = n;
    while (i > 0 && ++at[i - 1] == action_sets[i - 1].size()) at[--i] = 0;
    if (i == 0) return;
  }
}

double JointActionCount(const std::vector<std::vector<Attack>>& action_sets) {
  double count = 1.0;
  for (const auto& s : action_sets) count *= static_cast<double>(s.size());
  return count;
}

}  // namespace gig::mas
