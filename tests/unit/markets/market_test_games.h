// The markets the markets tests play on: a linear inverse demand a − bQ and
// firms F0, F1, ... with the given marginal costs and no capacity limit.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gig/markets/market_game.h"

namespace gig::markets::testing {

inline std::shared_ptr<const MarketGame> Game(double a, double b, std::vector<double> costs) {
  MarketModel m;
  m.a = a;
  m.b = b;
  for (std::size_t i = 0; i < costs.size(); ++i)
    m.firms.push_back({"F" + std::to_string(i), costs[i], 0.0});
  return std::make_shared<MarketGame>(std::move(m));
}

}  // namespace gig::markets::testing
