// The MAS instance generator library: plugin `mas` of kind generator.
#include "mas_generator.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest m;
  m.library = "gig-mas-generator";
  m.plugins.push_back(gig::PluginSpec{
      "mas", gig::kind::kGenerator, "1.0.0",
      "a random multi-layer robot network (placement, link rule, players) as a mas-connectivity config",
      gig::mas::gen::MasGenerator::ParamSchema(), gig::mas::gen::MasGenerator::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
