#include "gig/markets/market.h"

#include <algorithm>
#include <cmath>

#include "gig/error.h"

namespace gig::markets {

const MarketState& AsMarketState(const State& state, const std::string& who) {
  const auto* s = dynamic_cast<const MarketState*>(&state);
  if (s == nullptr) throw Error(who + ": given a state of another game");
  return *s;
}

int MarketModel::FirmIndex(const std::string& name) const {
  for (std::size_t i = 0; i < firms.size(); ++i)
    if (firms[i].name == name) return static_cast<int>(i);
  return -1;
}

std::unique_ptr<State> MarketState::Clone() const { return std::make_unique<MarketState>(*this); }

double MarketState::DistanceTo(const State& other) const {
  const auto* o = dynamic_cast<const MarketState*>(&other);
  if (o == nullptr || o->quantities_.size() != quantities_.size())
    throw Error("market: compared with a state of another game");
  double d = std::abs(tax_ - o->tax_);
  for (std::size_t i = 0; i < quantities_.size(); ++i)
    d = std::max(d, std::abs(quantities_[i] - o->quantities_[i]));
  return d;
}

double MarketState::Total() const {
  double t = 0.0;
  for (double q : quantities_) t += q;
  return t;
}

double MarketState::TotalExcept(int firm, int other) const {
  double t = 0.0;
  for (int i = 0; i < static_cast<int>(quantities_.size()); ++i)
    if (i != firm && i != other) t += quantities_[i];
  return t;
}

void QuantityMove::ApplyTo(State& state) const {
  auto* s = dynamic_cast<MarketState*>(&state);
  if (s == nullptr) throw Error("market: a firm's move applied to a state of another game");
  s->set_quantity(firm_, to_);
}

double QuantityMove::Size() const { return std::abs(to_ - from_); }

Json QuantityMove::ToJson() const { return Json{{name_, to_}}; }

void TaxMove::ApplyTo(State& state) const {
  auto* s = dynamic_cast<MarketState*>(&state);
  if (s == nullptr) throw Error("market: a tax applied to a state of another game");
  s->set_tax(to_);
}

double TaxMove::Size() const { return std::abs(to_ - from_); }

Json TaxMove::ToJson() const { return Json{{"tax", to_}}; }

double UnitCost(const MarketModel& model, const MarketState& state, int firm) {
  return model.firms.at(firm).cost + state.tax();
}

double Welfare(const MarketModel& model, const MarketState& state) {
  const double q = state.Total();
  double costs = 0.0;
  for (std::size_t i = 0; i < model.firms.size(); ++i)
    costs += model.firms[i].cost * state.quantity(static_cast<int>(i));
  return model.a * q - model.b * q * q / 2.0 - costs;
}

double BestResponseQuantity(const MarketModel& model, int firm, double others_total, double tax) {
  const double c = model.firms.at(firm).cost + tax;
  return std::max(0.0, (model.a - c - model.b * others_total) / (2.0 * model.b));
}

}  // namespace gig::markets
