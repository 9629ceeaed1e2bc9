// logit-player (plugin "logit"): a player of the finite game family that
// answers with its logit (quantal) response to the others' mixed strategies,
//   σᵢ(a) ∝ exp(λ · uᵢ(a, σ₋ᵢ)),
// instead of a best response: λ = 0 plays uniformly, λ → ∞ best-responds.
// A fixed point of these responses is a logit quantal response equilibrium.
// It shows a plugin of the third family built out of tree: it links
// gig::finite and uses the family's public state and moves.
//
//   {name: row, plugin: logit, rationality: 2.0}   (player defaults to its name)
#include <cmath>
#include <memory>

#include "gig/finite/finite_game.h"
#include "gig/finite/mixed_profile.h"
#include "gig/player.h"
#include "gig/plugin.h"

namespace {

class LogitPlayer : public gig::Player, public gig::StateControl {
 public:
  LogitPlayer(std::shared_ptr<const gig::finite::FiniteGame> game, int player, double rationality)
      : game_(std::move(game)), player_(player), rationality_(rationality) {}

  // No program to solve: the default properties (conic, never used).
  std::vector<std::string> Controls() const override { return {game_->named().players[player_]}; }

  gig::Response BestResponse(const gig::State& state,
                             const std::vector<std::shared_ptr<const gig::Action>>&,
                             gig::Solver&) override {
    const gig::finite::FiniteState& s = gig::finite::AsFinite(state, "logit");
    const Eigen::VectorXd values = gig::finite::ActionValues(game_->game(), s.profile(), player_);
    // Shifted by the largest value, so that exp never overflows.
    Eigen::VectorXd weights = (rationality_ * (values.array() - values.maxCoeff())).exp();
    const Eigen::VectorXd response = weights / weights.sum();
    const gig::finite::NamedGame& g = game_->named();
    gig::Response r;
    r.move = std::make_shared<gig::finite::StrategyMove>(player_, g.players[player_],
                                                         g.actions[player_],
                                                         s.profile()[player_], response);
    r.value = values.dot(response);  // its expected payoff if it plays the response
    r.solve.status = gig::SolveStatus::kOptimal;
    r.solve.solver_message = "closed form (logit response)";
    return r;
  }

 private:
  std::shared_ptr<const gig::finite::FiniteGame> game_;
  int player_;
  double rationality_;
};

gig::Manifest BuildManifest() {
  gig::PluginSpec spec;
  spec.name = "logit";
  spec.kind = gig::kind::kPlayer;
  spec.version = "1.0.0";
  spec.summary = "a finite-game player answering with its logit (quantal) response";
  spec.schema.String("player", "the game player it controls (default: the player's name)")
      .Default("");
  spec.schema.Double("rationality", "λ: 0 plays uniformly, large values best-respond")
      .Default(1.0)
      .Min(0.0);
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::finite::FiniteGame& game = gig::finite::RequireFinite(ctx, "logit");
    const std::string given = ctx.params.GetString("player");
    const std::string name = given.empty() ? ctx.params.GetString("name") : given;
    const int player = game.named().PlayerIndex(name);
    if (player < 0)
      throw ctx.params.Error(given.empty() ? "name" : "player",
                             "no player '" + name + "' in the game (players: " +
                                 game.named().PlayerList() + ")");
    game.NoteController(player, ctx.params.path());
    return std::make_unique<LogitPlayer>(
        std::static_pointer_cast<const gig::finite::FiniteGame>(ctx.game), player,
        ctx.params.GetDouble("rationality"));
  };
  gig::Manifest manifest;
  manifest.library = "gig-logit";
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
