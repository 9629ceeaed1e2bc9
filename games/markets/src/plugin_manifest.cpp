// The markets plugin library: the market game, the firm player, the market
// follower and the regulator.
#include "gig/markets/firm_player.h"
#include "gig/markets/market_game.h"
#include "gig/markets/market_follower.h"
#include "gig/markets/regulator.h"

namespace {

gig::Manifest BuildManifest() {
  using namespace gig;
  Manifest m;
  m.library = "gig-markets";
  m.plugins.push_back(PluginSpec{"market", kind::kGame, "1.0.0",
                                 "quantity competition with linear demand P = a − bQ (Cournot, "
                                 "Stackelberg, leaders with followers)",
                                 markets::MarketGameSchema(), markets::CreateMarketGame});
  m.plugins.push_back(PluginSpec{"market-firm", kind::kPlayer, "1.0.0",
                                 "a firm choosing its quantity: profit-maximising best response "
                                 "by an NLP (a Stackelberg leader when it anticipates a follower)",
                                 markets::FirmPlayer::ParamSchema(), markets::FirmPlayer::Create});
  m.plugins.push_back(PluginSpec{"market-follower", kind::kFollower, "1.0.0",
                                 "a follower firm, anticipated by its reaction to its leader",
                                 markets::MarketFollower::ParamSchema(),
                                 markets::MarketFollower::Create});
  m.plugins.push_back(PluginSpec{"market-regulator", kind::kPlayer, "1.0.0",
                                 "a per-unit tax on every firm, set to maximise total welfare "
                                 "(it leads a subgame of the firms)",
                                 markets::Regulator::ParamSchema(), markets::Regulator::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
