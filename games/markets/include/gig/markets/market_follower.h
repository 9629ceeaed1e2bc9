// The market follower (plugin "market-follower"): a firm that a leader
// anticipates as its Stackelberg follower. Its quantity is continuous, so it
// is anticipated by its reaction (stackelberg's anticipation: reaction): the
// leader embeds the follower's best response (see firm_program.h). Its best
// response to a state, recorded at every step, is the closed-form
// max(0, (a − c_F − bR)/(2b)), R the others' total; its value the price then.
// The follower firm must also be played (a market-firm player), so that the
// reaction the leader anticipates is what happens.
//
//   follower: {plugin: market-follower, firm: F}
#pragma once

#include <memory>
#include <string>

#include "gig/follower.h"
#include "gig/markets/market_game.h"

namespace gig::markets {

class MarketFollower : public Follower, public ReactionFunction {
 public:
  MarketFollower(std::shared_ptr<const MarketGame> game, int firm)
      : game_(std::move(game)), firm_(firm) {}
  // A reaction (no finite action set), its own profit as objective, exact.
  FollowerProperties Properties() const override {
    FollowerProperties p;
    p.reaction = true;
    p.exact = true;
    return p;
  }
  FollowerResponse BestResponse(const State& state) const override;
  std::shared_ptr<const Action> Reaction(const State& state) const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const MarketGame> game_;
  int firm_;
};

}  // namespace gig::markets
