// MarketGame's StatePerturbation: other starts of a game among firms, for a
// leader that evaluates more than one of its equilibria.
#include <algorithm>
#include <cmath>
#include <random>

#include "gig/error.h"
#include "gig/markets/market_game.h"

namespace gig::markets {

namespace {

// A uniform double in [0, 1) from the generator's raw bits (the standard's
// distributions are implementation-defined; these must be the same everywhere).
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::unique_ptr<State> MarketGame::PerturbedState(const State& state,
                                                  const std::vector<std::string>& parts,
                                                  std::uint64_t seed, double scale) const {
  if (!(std::isfinite(scale) && scale >= 0))
    throw Error("a perturbation's scale must be a finite number >= 0, got " + std::to_string(scale));
  auto out = std::make_unique<MarketState>(AsMarketState(state, "market"));
  std::mt19937_64 rng(seed);
  for (const std::string& part : parts) {
    const int firm = model_.FirmIndex(part);
    if (firm < 0) continue;  // not a firm (e.g. the regulator's tax)
    const double q = out->quantity(firm) + scale * (2.0 * Uniform(rng) - 1.0);
    out->set_quantity(firm, std::max(0.0, q));
  }
  return out;
}

}  // namespace gig::markets
