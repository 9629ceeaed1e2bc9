// The firm's decisions as the leader of a subgame (gig::ContinuousDecisions):
// its quantity, a point of [0, upper]. The leader's response method moves it
// there and plays the subgame after it.
#include <algorithm>
#include <cmath>

#include "gig/error.h"
#include "gig/markets/firm_player.h"

namespace gig::markets {

ContinuousDecisions::Box FirmPlayer::Bounds(const State& state) const {
  const MarketModel& m = game_->model();
  const MarketState& s = AsMarketState(state, "market-firm '" + m.firms[firm_].name + "'");
  // Beyond (a − cᵢ − t)/b its margin is negative even if no one else sells.
  const double unprofitable = std::max(0.0, (m.a - UnitCost(m, s, firm_)) / m.b);
  return Box{{0.0}, {std::max(unprofitable, s.quantity(firm_))}};
}

std::vector<double> FirmPlayer::Current(const State& state) const {
  return {AsMarketState(state, "market-firm '" + game_->model().firms[firm_].name + "'").quantity(firm_)};
}

std::shared_ptr<const Move> FirmPlayer::MoveTo(const State& state,
                                               const std::vector<double>& x) const {
  const std::string& name = game_->model().firms[firm_].name;
  const MarketState& s = AsMarketState(state, "market-firm '" + name + "'");
  if (x.size() != 1 || !std::isfinite(x[0]) || x[0] < 0.0)
    throw Error("market-firm '" + name + "': a decision is one quantity ≥ 0, got " +
                std::to_string(x.size()) + " number(s)" +
                (x.size() == 1 ? " (" + detail::ShortestDouble(x[0]) + ")" : ""));
  return std::make_shared<QuantityMove>(firm_, name, s.quantity(firm_), x[0]);
}

}  // namespace gig::markets
