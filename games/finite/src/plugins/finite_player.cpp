#include "finite_player.h"

#include <algorithm>

#include "gig/finite/best_reply.h"
#include "gig/finite/finite_reply.h"
#include "gig/finite/memory_plan.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/stackelberg_commitment.h"
#include "gig/text.h"

namespace gig::finite {

std::vector<std::string> FinitePlayer::Controls() const {
  return {game_->named().players[player_]};
}

MemoryPlan FinitePlayer::PlannedMemory() const {
  if (!leads_) return {};
  const NormalFormGame& game = game_->game();
  int follower_actions = 1;
  for (int p = 0; p < game.num_players(); ++p)
    if (p != player_) follower_actions = std::max(follower_actions, game.num_actions(p));
  return CommitmentMemory(game.num_actions(player_), follower_actions);
}

double FinitePlayer::ValueAt(const State& state, const FollowerResponse* reply) const {
  if (reply) return reply->value;
  return ExpectedPayoffs(game_->game(), AsFinite(state, "finite-player").profile())[player_];
}

std::shared_ptr<const Move> FinitePlayer::MoveTo(const FiniteState& state,
                                                 const Eigen::VectorXd& to) const {
  const NamedGame& g = game_->named();
  return std::make_shared<StrategyMove>(player_, g.players[player_], g.actions[player_],
                                        state.profile()[player_], to);
}

Response FinitePlayer::BestResponse(const State& state,
                                    const std::vector<std::shared_ptr<const Action>>& anticipated,
                                    Solver& solver) {
  const FiniteState& s = AsFinite(state, "finite-player");
  const std::string& name = game_->named().players[player_];
  if (anticipated.empty()) return Alone(s);
  int follower = -1;
  for (const auto& action : anticipated) {
    const auto* reply = dynamic_cast<const FiniteReply*>(action.get());
    if (reply == nullptr)
      throw Error("finite-player '" + name +
                  "' anticipates only a finite-follower (follower: {plugin: finite-follower})");
    if (follower >= 0 && reply->player() != follower)
      throw Error("finite-player '" + name + "' anticipates one follower only");
    follower = reply->player();
  }
  if (follower == player_) throw Error("finite-player '" + name + "' cannot follow itself");
  return Commit(s, follower, solver);
}

Response FinitePlayer::Alone(const FiniteState& s) const {
  const NormalFormGame& game = game_->game();
  const Eigen::VectorXd values = ActionValues(game, s.profile(), player_);
  std::vector<int> best = BestReplies(values, PayoffRange(game, player_));
  int action = best.front();
  if (favour_ >= 0) {
    // The tie that is best for the favoured player, the others as they are.
    Eigen::VectorXd theirs(values.size());
    MixedProfile trial = s.profile();
    for (int a = 0; a < values.size(); ++a) {
      trial[player_] = Eigen::VectorXd::Unit(values.size(), a);
      theirs[a] = ExpectedPayoffs(game, trial)[favour_];
    }
    action = Favoured(best, theirs, PayoffRange(game, favour_));
  }
  Response r;
  r.move = MoveTo(s, Eigen::VectorXd::Unit(values.size(), action));
  r.value = values[action];
  r.solve.status = SolveStatus::kOptimal;
  r.solve.solver_code = 0;
  r.solve.solver_message = "pure best response (no solver)";
  r.details["action"] = game_->named().actions[player_][action];
  r.details["action_values"] = StrategyJson(game_->named().actions[player_], values);
  return r;
}

Response FinitePlayer::Commit(const FiniteState& s, int follower, Solver& solver) const {
  const NamedGame& g = game_->named();
  // Leader's actions as rows, the follower's as columns, whichever player
  // leads; any other players keep their current mixed strategies.
  const PairPayoffs pair = ReduceToPair(g.game, s.profile(), player_, follower);
  const StackelbergCommitment c = SolveCommitmentLps(pair.leader, pair.follower, AsConic(solver));

  Response r;
  r.move = MoveTo(s, s.profile()[player_]);  // stay unless every LP was usable or infeasible
  r.solve.status = SolveStatus::kOptimal;
  r.solve.solver_code = 0;
  r.solve.solver_message = "multiple LPs, one per follower reply";
  Json lps = Json::array();
  const FollowerReplyLp* failed = nullptr;
  for (const FollowerReplyLp& lp : c.lps) {
    r.solve.iterations += lp.iterations;
    r.solve.seconds += lp.seconds;
    Json j{{"reply", g.actions[follower][lp.reply]},
           {"status", ToString(lp.status)},
           {"solver_code", lp.solver_code},
           {"solver_message", lp.solver_message}};
    if (IsUsable(lp.status)) j["leader_value"] = lp.leader_value;
    lps.push_back(j);
    if (lp.status == SolveStatus::kReducedAccuracy && r.solve.status == SolveStatus::kOptimal)
      r.solve.status = SolveStatus::kReducedAccuracy;
    if (!failed && !IsUsable(lp.status) && lp.status != SolveStatus::kInfeasible) failed = &lp;
  }
  r.details["lps"] = lps;
  r.details["follower"] = g.players[follower];
  if (failed) {
    // A commitment without this LP could be wrong: report it, stay.
    r.solve.status = failed->status;
    r.solve.solver_code = failed->solver_code;
    r.solve.solver_message = "the LP for follower reply " + g.actions[follower][failed->reply] +
                             ": " + failed->solver_message;
    return r;
  }
  if (c.follower_reply < 0) {
    r.solve.status = SolveStatus::kFailed;
    r.solve.solver_message = "the solver found every follower reply's LP infeasible, but some "
                             "reply is a best reply to any commitment";
    return r;
  }
  r.move = MoveTo(s, c.leader_strategy);
  r.value = c.leader_value;
  r.details["follower_reply"] = g.actions[follower][c.follower_reply];
  r.details["follower_value"] = c.follower_value;
  return r;
}

Schema FinitePlayer::ParamSchema() {
  Schema s;
  s.String("player", "the game player it controls (\"\": the one named like this player)")
      .Default("");
  s.String("favour",
           "break ties between best replies in this game player's favour (\"\": lowest action "
           "index); a Stackelberg follower played in the top game favours its leader")
      .Default("");
  return s;
}

int GamePlayerNamed(const Params& params, const std::string& key, const std::string& name,
                    const NamedGame& g) {
  const int player = g.PlayerIndex(name);
  if (player < 0)
    throw params.Error(key, "no player '" + Printable(name) + "' in the game (players: " +
                                g.PlayerList() + ")");
  return player;
}

int GamePlayerOf(const CreateContext& ctx, const NamedGame& g) {
  const std::string given = ctx.params.GetString("player");
  const std::string key = given.empty() ? "name" : "player";
  const std::string name = given.empty() ? ctx.params.GetString("name") : given;
  return GamePlayerNamed(ctx.params, key, name, g);
}

std::unique_ptr<PluginObject> FinitePlayer::Create(const CreateContext& ctx) {
  const FiniteGame& game = RequireFinite(ctx, "finite-player");
  const NamedGame& g = game.named();
  const int player = GamePlayerOf(ctx, g);
  int favour = -1;
  if (const std::string f = ctx.params.GetString("favour"); !f.empty()) {
    favour = GamePlayerNamed(ctx.params, "favour", f, g);
    if (favour == player)
      throw ctx.params.Error("favour", "a player breaks its ties in another player's favour");
  }
  game.NoteController(player, ctx.params.path());
  const bool leads = ctx.params.Has("anticipates") && ctx.params.Raw("anticipates").IsMap();
  return std::make_unique<FinitePlayer>(std::static_pointer_cast<const FiniteGame>(ctx.game),
                                        player, favour, leads);
}

}  // namespace gig::finite
