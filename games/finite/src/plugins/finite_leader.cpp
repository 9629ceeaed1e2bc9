#include "finite_leader.h"

#include "gig/finite/best_reply.h"
#include "gig/finite/followers_commitment.h"
#include "gig/finite/mixed_profile.h"
#include "gig/text.h"
#include "finite_player.h"  // GamePlayerOf
#include "pure_nash_concept.h"

namespace gig::finite {

std::vector<std::string> FiniteLeader::Controls() const {
  return {game_->named().players[player_]};
}

std::shared_ptr<const Move> FiniteLeader::MoveTo(const FiniteState& state,
                                                 const Eigen::VectorXd& to) const {
  const NamedGame& g = game_->named();
  return std::make_shared<StrategyMove>(player_, g.players[player_], g.actions[player_],
                                        state.profile()[player_], to);
}

Response FiniteLeader::BestResponse(const State& state,
                                    const std::vector<std::shared_ptr<const Action>>& anticipated,
                                    Solver&) {
  if (!anticipated.empty())
    throw Error("finite-leader '" + game_->named().players[player_] +
                "' leads a game of followers (follower: {concept: pure-nash, ...}); to lead one "
                "finite-follower use finite-player");
  const FiniteState& s = AsFinite(state, "finite-leader");
  const Eigen::VectorXd values = ActionValues(game_->game(), s.profile(), player_);
  const int action = BestReplies(values, PayoffRange(game_->game(), player_)).front();
  Response r;
  r.move = MoveTo(s, Eigen::VectorXd::Unit(values.size(), action));
  r.value = values[action];
  r.solve.status = SolveStatus::kOptimal;
  r.solve.solver_code = 0;
  r.solve.solver_message = "pure best response (no solver)";
  r.details["action"] = game_->named().actions[player_][action];
  return r;
}

std::vector<std::shared_ptr<const Move>> FiniteLeader::Decisions(const State& state) const {
  const FiniteState& s = AsFinite(state, "finite-leader");
  std::vector<std::shared_ptr<const Move>> decisions;
  const int m = game_->game().num_actions(player_);
  for (int i = 0; i < m; ++i) decisions.push_back(MoveTo(s, Eigen::VectorXd::Unit(m, i)));
  return decisions;
}

double FiniteLeader::ValueAt(const State& state, const FollowerResponse*) const {
  return ExpectedPayoffs(game_->game(), AsFinite(state, "finite-leader").profile())[player_];
}

std::string FiniteLeader::Refuses(const GameNode& game) const {
  const auto* pure = dynamic_cast<const PureNashConcept*>(game.dynamics.get());
  const NamedGame& g = game_->named();
  if (!pure)
    return "finite-leader computes its commitment against followers playing pure-nash (concept: "
           "pure-nash, favour: " + g.players[player_] + "); this game's concept is '" +
           game.concept_name + "'";
  if (pure->favour() != player_ || pure->rule() != EquilibriumRule::kOptimistic)
    return "its multiple LPs compute the optimistic commitment, the followers' equilibrium best "
           "for " + g.players[player_] + " (favour: " + g.players[player_] +
           ", select: optimistic); the game selects " + pure->RuleName() +
           " (pessimistic commitments: use response: enumerate, over pure commitments)";
  try {
    for (int f : ControlledGamePlayers(g, game.players, "finite-leader"))
      if (f == player_) return "its followers' game has the leader among its players";
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Response FiniteLeader::Decide(const GameNode& game, const State& state, Solver& solver) const {
  const NamedGame& g = game_->named();
  const FiniteState& s = AsFinite(state, "finite-leader");
  FollowersRoles roles{player_, ControlledGamePlayers(g, game.players, "finite-leader")};
  const FollowersCommitment c = SolveFollowersCommitmentLps(g.game, s.profile(), roles, AsConic(solver));

  const auto profile_json = [&](const std::vector<int>& profile) {
    Json j = Json::object();
    for (std::size_t f = 0; f < profile.size(); ++f)
      j[g.players[roles.followers[f]]] = g.actions[roles.followers[f]][profile[f]];
    return j;
  };
  Response r;
  r.solve.status = SolveStatus::kOptimal;
  r.solve.solver_code = 0;
  r.solve.solver_message = "multiple LPs, one per pure profile of the followers";
  Json lps = Json::array();
  const FollowersProfileLp* failed = nullptr;
  const FollowersProfileLp* unverified = nullptr;
  int feasible = 0;
  for (const FollowersProfileLp& e : c.lps) {
    r.solve.iterations += e.lp.iterations;
    r.solve.seconds += e.lp.seconds;
    Json j{{"profile", profile_json(e.profile)}, {"status", ToString(e.lp.status)}};
    if (IsUsable(e.lp.status)) {
      j["leader_value"] = e.lp.leader_value;
      j["equilibrium"] = e.equilibrium;
      feasible += e.equilibrium ? 1 : 0;
      // Usable but not an equilibrium at its x: the solver's x was not exact enough.
      if (!e.equilibrium && !unverified) unverified = &e;
    }
    lps.push_back(j);
    if (!failed && !IsUsable(e.lp.status) && e.lp.status != SolveStatus::kInfeasible)
      failed = &e;
  }
  r.details["lps"] = lps;
  r.details["feasible_profiles"] = feasible;
  if (failed) {  // a commitment without this LP could be wrong: report it, stay
    r.solve.status = failed->lp.status;
    r.solve.solver_code = failed->lp.solver_code;
    r.solve.solver_message = "the LP for the followers' profile " + profile_json(failed->profile).dump() +
                             ": " + failed->lp.solver_message;
    return r;
  }
  if (c.followers_profile.empty()) {
    r.solve.status = SolveStatus::kInfeasible;
    r.solve.solver_message = "no commitment makes any pure profile of the followers an "
                             "equilibrium of their game: the leader stays";
    return r;
  }
  if (unverified) {
    r.solve.status = SolveStatus::kReducedAccuracy;
    r.solve.solver_message += "; the LP for " + profile_json(unverified->profile).dump() +
                              " was solved, but its profile is not an equilibrium at its x to the "
                              "tie tolerance: it was left out";
  }
  r.move = MoveTo(s, c.leader_strategy);
  r.value = c.leader_value;
  r.details["commitment"] = StrategyJson(g.actions[player_], c.leader_strategy);
  r.details["followers_profile"] = profile_json(c.followers_profile);
  r.details["value"] = c.leader_value;
  return r;
}

Schema FiniteLeader::ParamSchema() {
  Schema s;
  s.String("player", "the game player it controls (\"\": the one named like this player)")
      .Default("");
  return s;
}

std::unique_ptr<PluginObject> FiniteLeader::Create(const CreateContext& ctx) {
  const FiniteGame& game = RequireFinite(ctx, "finite-leader");
  const NamedGame& g = game.named();
  const int player = GamePlayerOf(ctx, g);
  game.NoteController(player, ctx.params.path());
  return std::make_unique<FiniteLeader>(std::static_pointer_cast<const FiniteGame>(ctx.game), player);
}

}  // namespace gig::finite
