// The firm player (plugin "market-firm"): controls one firm's quantity. Its
// best response is the firm's profit-maximising quantity, the others' held
// fixed, from the nonlinear program of firm_program.h solved by the
// configured NLP solver. Anticipating a follower (stackelberg with
// anticipation: reaction, follower: {plugin: market-follower, firm: F}), it
// is a Stackelberg leader: it maximises its profit with F's best response
// embedded, both of its branches (F produces; F is kept out) solved and the
// better taken. A failed solve of either is recorded and the firm stays.
// Leading a subgame (a follower that is a game, response: local), its
// decision is its quantity in [0, (a − cᵢ − t)/b] (firm_decisions.cpp).
//
//   {name: L, plugin: market-firm, firm: L}     (firm defaults to the player's name)
#pragma once

#include <memory>
#include <string>

#include "gig/leader_decisions.h"
#include "gig/markets/market_game.h"
#include "gig/player.h"

namespace gig::markets {

class FirmPlayer : public Player,
                   public StateControl,
                   public CertifiableValue,
                   public ContinuousDecisions {
 public:
  FirmPlayer(std::shared_ptr<const MarketGame> game, int firm)
      : game_(std::move(game)), firm_(firm) {}
  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override;
  // A firm's program is an NLP; it anticipates a follower by its reaction.
  PlayerProperties Properties() const override {
    PlayerProperties p;
    p.program = ProgramClass::kNonlinear;
    p.anticipates_action_sets = false;
    p.anticipates_reactions = true;
    return p;
  }
  // Its firm's quantity.
  std::vector<std::string> Controls() const override;
  // For the certificate (firm_certificate.cpp): its profit, the follower's
  // quantity replaced by its reply; its best response in closed form.
  double ValueAt(const State& state, const FollowerResponse* reply) const override;
  std::optional<Response> ClosedFormResponse(
      const State& state,
      const std::vector<std::shared_ptr<const Action>>& anticipated) const override;

  // As the leader of a subgame: its quantity, in [0, upper] with upper =
  // max(0, (a − cᵢ − t)/b), beyond which its margin P − cᵢ − t is negative
  // whatever the others produce (P ≤ a − bqᵢ), or its current quantity if
  // that is larger (the box holds where it stands).
  Box Bounds(const State& state) const override;
  std::vector<double> Current(const State& state) const override;
  std::shared_ptr<const Move> MoveTo(const State& state,
                                     const std::vector<double>& x) const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const MarketGame> game_;
  int firm_;
};

}  // namespace gig::markets
