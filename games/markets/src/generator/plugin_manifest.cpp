// The market instance generator library: plugin `markets` of kind generator.
#include "market_generator.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest m;
  m.library = "gig-markets-generator";
  m.plugins.push_back(gig::PluginSpec{
      "markets", gig::kind::kGenerator, "1.0.0",
      "a random linear market (demand, costs, leaders) as a market config",
      gig::markets::gen::MarketGenerator::ParamSchema(), gig::markets::gen::MarketGenerator::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
