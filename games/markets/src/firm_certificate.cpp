// The firm's capability for the certificate (gig::CertifiableValue): its
// profit where it stands and its best response in closed form
// (docs/markets.md), alone or as a Stackelberg leader, every cost under the
// state's tax (cᵢ + t).
#include <algorithm>

#include "gig/error.h"
#include "gig/markets/firm_player.h"

namespace gig::markets {

double FirmPlayer::ValueAt(const State& state, const FollowerResponse* reply) const {
  const MarketModel& m = game_->model();
  MarketState s = AsMarketState(state, "market-firm '" + m.firms[firm_].name + "'");
  // The follower's reply replaces its quantity.
  if (reply) {
    if (const auto* q = dynamic_cast<const QuantityAction*>(reply->action.get())) {
      const int f = m.FirmIndex(q->ToJson()["firm"].get<std::string>());
      if (f >= 0) s.set_quantity(f, q->quantity());
    }
  }
  return (m.Price(s.Total()) - UnitCost(m, s, firm_)) * s.quantity(firm_);
}

std::optional<Response> FirmPlayer::ClosedFormResponse(
    const State& state, const std::vector<std::shared_ptr<const Action>>& anticipated) const {
  const MarketModel& m = game_->model();
  const std::string& name = m.firms[firm_].name;
  const MarketState& s = AsMarketState(state, "market-firm '" + name + "'");
  int follower = -1;
  for (const auto& action : anticipated) {
    const auto* reaction = dynamic_cast<const FollowerReaction*>(action.get());
    if (reaction == nullptr || follower >= 0) return std::nullopt;  // not a market leader's
    follower = reaction->firm();
  }
  const double a = m.a, b = m.b, c = UnitCost(m, s, firm_);
  Response r;
  double q = 0.0;
  if (follower < 0) {
    const double rest = s.TotalExcept(firm_);
    q = BestResponseQuantity(m, firm_, rest, s.tax());
    r.value = (a - b * (rest + q) - c) * q;
  } else {
    // F's reply to q: max(0, (a − c_F − b(R₋ + q))/(2b)); it produces for q < T.
    const double rest = s.TotalExcept(firm_, follower);
    const double cf = UnitCost(m, s, follower);
    const double threshold = std::max(0.0, (a - cf - b * rest) / b);
    auto profit = [&](double x) {
      const double qf = std::max(0.0, (a - cf - b * (rest + x)) / (2 * b));
      return (a - b * (rest + x + qf) - c) * x;
    };
    // Each branch's concave profit, maximised over its interval.
    const double produces = std::clamp((a + cf - 2 * c - b * rest) / (2 * b), 0.0, threshold);
    const double out = std::max(threshold, (a - c - b * rest) / (2 * b));
    q = profit(out) > profit(produces) ? out : produces;
    r.value = profit(q);
    r.details["follower_out"] = a - cf - b * (rest + q) <= 0.0;
  }
  r.move = std::make_shared<QuantityMove>(firm_, name, s.quantity(firm_), q);
  r.solve.status = SolveStatus::kOptimal;
  r.solve.solver_message = "closed form";
  r.details["quantity"] = q;
  return r;
}

}  // namespace gig::markets
