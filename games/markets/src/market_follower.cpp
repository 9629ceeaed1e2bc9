#include "gig/markets/market_follower.h"

#include "gig/error.h"

namespace gig::markets {

FollowerResponse MarketFollower::BestResponse(const State& state) const {
  const auto* s = dynamic_cast<const MarketState*>(&state);
  if (s == nullptr) throw Error("market-follower: given a state of another game");
  const MarketModel& m = game_->model();
  const double rest = s->TotalExcept(firm_);
  const double q = BestResponseQuantity(m, firm_, rest, s->tax());
  FollowerResponse r;
  r.action = std::make_shared<QuantityAction>(m.firms[firm_].name, q);
  r.value = m.Price(rest + q);
  r.evaluations = 1;
  return r;
}

std::shared_ptr<const Action> MarketFollower::Reaction(const State&) const {
  return std::make_shared<FollowerReaction>(firm_, game_->model().firms[firm_].name);
}

Schema MarketFollower::ParamSchema() {
  Schema s;
  s.String("firm", "the follower firm of the model (it must also be a player's firm)")
      .Required()
      .AsName();
  return s;
}

std::unique_ptr<PluginObject> MarketFollower::Create(const CreateContext& ctx) {
  const MarketGame& game = RequireMarket(ctx);
  const std::string name = ctx.params.GetString("firm");
  const int firm = game.model().FirmIndex(name);
  if (firm < 0) {
    std::string list;
    for (const Firm& f : game.model().firms) list += (list.empty() ? "" : ", ") + f.name;
    throw ctx.params.Error("firm", "no firm '" + name + "' in the model (firms: " + list + ")");
  }
  game.NoteFollower(firm, ctx.params, "firm");
  return std::make_unique<MarketFollower>(std::static_pointer_cast<const MarketGame>(ctx.game),
                                          firm);
}

}  // namespace gig::markets
