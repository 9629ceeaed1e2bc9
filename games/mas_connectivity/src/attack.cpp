#include "gig/mas/attack.h"

#include <algorithm>

namespace gig::mas {

ActionDeclaration AttackDeclaration(bool links, bool robots) {
  ActionDeclaration d;
  if (links) d.items.push_back(kLinksItem);
  if (robots) d.items.push_back(kRobotsItem);
  d.value_rule = kRemainingNetworkRule;
  return d;
}

bool DeclaresItem(const ActionDeclaration& declaration, const std::string& item) {
  return std::find(declaration.items.begin(), declaration.items.end(), item) !=
         declaration.items.end();
}

bool IsMasAttackDeclaration(const ActionDeclaration& declaration) {
  if (declaration.items.empty()) return false;
  for (const std::string& item : declaration.items)
    if (item != kLinksItem && item != kRobotsItem) return false;
  return declaration.value_rule.empty() || declaration.value_rule == kRemainingNetworkRule;
}

NetworkOf NetworkAfterAttack(const Model& model, NetworkOf network, const std::vector<int>& links,
                             const std::vector<int>& robots) {
  for (int k : links) {
    network.removed[static_cast<std::size_t>(k)] = true;
    network.weights(k) = 0.0;
  }
  if (robots.empty()) return network;
  std::vector<bool> gone(static_cast<std::size_t>(model.num_robots()), false);
  for (int r : robots) gone[static_cast<std::size_t>(r)] = true;
  for (std::size_t k = 0; k < model.links().size(); ++k) {
    const Link& l = model.links()[k];
    if (gone[static_cast<std::size_t>(l.i)] || gone[static_cast<std::size_t>(l.j)]) {
      network.removed[k] = true;
      network.weights(static_cast<Eigen::Index>(k)) = 0.0;
    }
  }
  network.alive.erase(std::remove_if(network.alive.begin(), network.alive.end(),
                                     [&](int r) { return gone[static_cast<std::size_t>(r)]; }),
                      network.alive.end());
  return network;
}

double Lambda2AfterAttack(const Model& model, NetworkOf network, const std::vector<int>& links,
                          const std::vector<int>& robots) {
  return Lambda2(model, NetworkAfterAttack(model, std::move(network), links, robots));
}

}  // namespace gig::mas
