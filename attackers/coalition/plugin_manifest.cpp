// The attack coalition plugin library.
#include "attack_coalition.h"

namespace {

gig::Manifest BuildManifest() {
  using gig::mas::AttackCoalition;
  gig::Manifest m;
  m.library = "gig-coalition";
  m.plugins.push_back(gig::PluginSpec{
      "attack-coalition", gig::kind::kFollower, "1.0.0",
      "several attackers cutting links together: their joint worst case (rule: team) or "
      "where their best-response dynamics end (rule: nash)",
      AttackCoalition::ParamSchema(), AttackCoalition::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
