// The random-failures follower plugin library.
#include "random_failures.h"

namespace {

gig::Manifest BuildManifest() {
  using gig::mas::RandomFailures;
  gig::Manifest m;
  m.library = "gig-random-failures";
  m.plugins.push_back(gig::PluginSpec{
      "random-failures", gig::kind::kFollower, "1.0.0",
      "each link or robot fails independently with probability p: the expected λ₂ left, or its "
      "α-quantile or CVaR (enumeration, or Monte Carlo with a confidence interval)",
      RandomFailures::ParamSchema(), RandomFailures::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
