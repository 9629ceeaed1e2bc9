#include "gig/markets/regulator.h"

#include <algorithm>
#include <cmath>

#include "gig/error.h"

namespace gig::markets {

const MarketState& Regulator::AsMarketState(const State& state) const {
  return markets::AsMarketState(state, "market-regulator '" + name_ + "'");
}

Response Regulator::BestResponse(const State& state,
                                 const std::vector<std::shared_ptr<const Action>>& anticipated,
                                 Solver&) {
  if (!anticipated.empty())
    throw Error("market-regulator '" + name_ +
                "' anticipates no follower plugin: it leads a subgame of firms (anticipates: "
                "{concept: stackelberg, response: local, follower: {concept: nash, ...}})");
  const MarketState& s = AsMarketState(state);
  // The quantities held fixed, the tax only moves money between the firms
  // and the regulator: every t gives the same welfare, so staying is optimal.
  Response r;
  r.move = std::make_shared<TaxMove>(s.tax(), s.tax());
  r.value = Welfare(game_->model(), s);
  r.solve.status = SolveStatus::kOptimal;
  r.solve.solver_message = "closed form: with the quantities fixed the tax is a transfer";
  r.details["tax"] = s.tax();
  return r;
}

double Regulator::ValueAt(const State& state, const FollowerResponse*) const {
  return Welfare(game_->model(), AsMarketState(state));
}

ContinuousDecisions::Box Regulator::Bounds(const State&) const { return Box{{min_}, {max_}}; }

std::vector<double> Regulator::Current(const State& state) const {
  return {AsMarketState(state).tax()};
}

std::shared_ptr<const Move> Regulator::MoveTo(const State& state,
                                              const std::vector<double>& x) const {
  const MarketState& s = AsMarketState(state);
  if (x.size() != 1 || !(x[0] >= min_ && x[0] <= max_))
    throw Error("market-regulator '" + name_ + "': a decision is one tax in [" +
                detail::ShortestDouble(min_) + ", " + detail::ShortestDouble(max_) + "], got " +
                (x.size() == 1 ? detail::ShortestDouble(x[0])
                               : std::to_string(x.size()) + " numbers"));
  return std::make_shared<TaxMove>(s.tax(), x[0]);
}

Schema Regulator::ParamSchema() {
  auto box = std::make_shared<Schema>();
  box->Double("min", "the lowest tax per unit (negative: a subsidy)").Required();
  box->Double("max", "the highest tax per unit (≥ min)").Required();
  Schema s;
  s.Object("tax", box, "the box of per-unit taxes t the regulator may set on every firm")
      .Required();
  return s;
}

std::unique_ptr<PluginObject> Regulator::Create(const CreateContext& ctx) {
  const MarketGame& game = RequireMarket(ctx);
  const Params box = ctx.params.Child("tax");
  const double min = box.GetDouble("min"), max = box.GetDouble("max");
  if (!(min <= max))
    throw box.Error("max", "expected max ≥ min = " + detail::ShortestDouble(min) + ", got " +
                               detail::ShortestDouble(max));
  game.NoteRegulator(min, max, std::clamp(0.0, min, max), ctx.params);
  return std::make_unique<Regulator>(std::static_pointer_cast<const MarketGame>(ctx.game),
                                     ctx.params.Has("name") ? ctx.params.GetString("name")
                                                            : std::string("regulator"),
                                     min, max);
}

}  // namespace gig::markets
