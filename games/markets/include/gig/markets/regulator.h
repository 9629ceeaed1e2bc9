// The regulator (plugin "market-regulator"): sets one per-unit tax t on every
// firm (negative: a subsidy), within the box `tax: {min, max}`, to maximise
// total welfare, consumer surplus + profits + tax revenue,
//
//   W = aQ − bQ²/2 − Σ cᵢqᵢ        (the tax is a transfer: it cancels out).
//
// The tax acts only through the firms' response to it, so the regulator
// leads a subgame of the firms (anticipates: {concept: stackelberg,
// response: local, follower: {concept: nash, players: [...]}}): its decision
// is t (gig::ContinuousDecisions), its value W at the subgame's end
// (gig::CertifiableValue). Called directly, with the quantities held fixed, W
// does not depend on t: staying is a best response, and it stays.
//
//   {name: R, plugin: market-regulator, tax: {min: -10, max: 10}}
//
// The tax starts at 0, or at the bound nearest 0 when 0 is outside the box.
#pragma once

#include <memory>
#include <string>

#include "gig/leader_decisions.h"
#include "gig/markets/market_game.h"
#include "gig/player.h"

namespace gig::markets {

class Regulator : public Player,
                  public StateControl,
                  public CertifiableValue,
                  public ContinuousDecisions {
 public:
  Regulator(std::shared_ptr<const MarketGame> game, std::string name, double min, double max)
      : game_(std::move(game)), name_(std::move(name)), min_(min), max_(max) {}
  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override;
  // A market's programs are NLPs; the regulator anticipates no follower
  // plugin (only a subgame of firms).
  PlayerProperties Properties() const override {
    PlayerProperties p;
    p.program = ProgramClass::kNonlinear;
    p.anticipates_action_sets = false;
    p.anticipates_reactions = false;
    return p;
  }
  // The part "tax".
  std::vector<std::string> Controls() const override { return {"tax"}; }
  // The welfare W at `state` (nothing to reply: it has no follower plugin).
  double ValueAt(const State& state, const FollowerResponse* reply) const override;
  // Its decision: t in [min, max].
  Box Bounds(const State& state) const override;
  std::vector<double> Current(const State& state) const override;
  std::shared_ptr<const Move> MoveTo(const State& state,
                                     const std::vector<double>& x) const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  const MarketState& AsMarketState(const State& state) const;

  std::shared_ptr<const MarketGame> game_;
  std::string name_;
  double min_, max_;
};

}  // namespace gig::markets
