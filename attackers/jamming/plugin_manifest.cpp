// The jamming attacker plugin library.
#include "jamming_exact.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest m;
  m.library = "gig-jamming";
  m.plugins.push_back(gig::PluginSpec{
      "jamming-exact", gig::kind::kAttacker, "1.0.0",
      "jams the ψ links whose loss minimises λ₂, by exhaustive enumeration",
      gig::mas::ExactJammer::ParamSchema(), gig::mas::ExactJammer::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
