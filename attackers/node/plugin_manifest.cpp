// The robot and cost attacker plugin library.
#include "mixed_attacker.h"
#include "robot_attackers.h"

namespace {

gig::Manifest BuildManifest() {
  using gig::mas::MixedAttacker;
  using gig::mas::RobotAttacker;
  gig::Manifest m;
  m.library = "gig-node-attack";
  m.plugins.push_back(gig::PluginSpec{
      "node-exact", gig::kind::kFollower, "1.0.0",
      "removes the ψ robots whose loss minimises λ₂ of the remaining network (branch and bound, "
      "or enumeration)",
      RobotAttacker::ExactSchema(), RobotAttacker::CreateExact});
  m.plugins.push_back(gig::PluginSpec{
      "node-greedy", gig::kind::kFollower, "1.0.0",
      "removes one robot at a time, each the single loss that minimises λ₂ of what remains",
      RobotAttacker::GreedySchema(), RobotAttacker::CreateGreedy});
  m.plugins.push_back(gig::PluginSpec{
      "mixed-exact", gig::kind::kFollower, "1.0.0",
      "cuts links and removes robots at a total cost ≤ its budget, minimising λ₂ of what remains",
      MixedAttacker::ParamSchema(), MixedAttacker::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
