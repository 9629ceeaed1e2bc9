// The jamming attacker plugin library.
#include "jamming_exact.h"
#include "jamming_greedy.h"

namespace {

gig::Manifest BuildManifest() {
  using gig::mas::ExactJammer;
  using gig::mas::GreedyJammer;
  gig::Manifest m;
  m.library = "gig-jamming";
  m.plugins.push_back(
      gig::PluginSpec{"jamming-exact", gig::kind::kFollower, "1.1.0",
                      "jams the ψ links whose loss minimises λ₂ (branch and bound, or enumeration)",
                      ExactJammer::ParamSchema(), ExactJammer::Create});
  m.plugins.push_back(gig::PluginSpec{
      "jamming-greedy", gig::kind::kFollower, "1.0.0",
      "jams the ψ links with the largest w(u_i - u_j)^2 for the Fiedler vector u (paper §6.A)",
      GreedyJammer::ParamSchema(), GreedyJammer::CreateOneShot});
  m.plugins.push_back(gig::PluginSpec{
      "jamming-greedy-iterative", gig::kind::kFollower, "1.0.0",
      "jams one link at a time, the largest w(u_i - u_j)^2, recomputing u after each cut",
      GreedyJammer::ParamSchema(), GreedyJammer::CreateIterative});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
