#include "gig/markets/firm_player.h"

#include <algorithm>

#include "gig/markets/firm_program.h"
#include "gig/error.h"
#include "gig/text.h"

namespace gig::markets {

namespace {
std::string FirmList(const MarketModel& m) {
  std::string s;
  for (const Firm& f : m.firms) s += (s.empty() ? "" : ", ") + f.name;
  return s;
}
}  // namespace

std::vector<std::string> FirmPlayer::Controls() const {
  return {game_->model().firms[firm_].name};
}

Response FirmPlayer::BestResponse(const State& state,
                                  const std::vector<std::shared_ptr<const Action>>& anticipated,
                                  Solver& solver) {
  const MarketModel& model = game_->model();
  const std::string& name = model.firms[firm_].name;
  const auto* s = dynamic_cast<const MarketState*>(&state);
  if (s == nullptr) throw Error("market-firm '" + name + "': given a state of another game");
  int follower = -1;
  for (const auto& action : anticipated) {
    const auto* reaction = dynamic_cast<const FollowerReaction*>(action.get());
    if (reaction == nullptr)
      throw Error("market-firm '" + name +
                  "' anticipates only a market follower's reaction (anticipates: {concept: "
                  "stackelberg, anticipation: reaction, follower: {plugin: market-follower}})");
    if (follower >= 0) throw Error("market-firm '" + name + "' anticipates one follower only");
    follower = reaction->firm();
  }

  const double now = s->quantity(firm_);
  Response response;
  response.move = std::make_shared<QuantityMove>(firm_, name, now, now);  // stay unless solved
  NonlinearResult r = AsNonlinear(solver).Solve(FirmProgram(model, *s, firm_, follower));
  if (follower >= 0) {
    // The follower's reaction has two branches: it produces (the program
    // above) or the leader keeps it out. The leader's best response is the
    // better optimum of the two; a branch may be infeasible (F produces at
    // any q_L, or at none), but any other failure is reported.
    NonlinearResult out =
        AsNonlinear(solver).Solve(FirmProgram(model, *s, firm_, follower, FollowerBranch::kFollowerOut));
    const int iterations = r.iterations + out.iterations;
    const double seconds = r.seconds + out.seconds;
    auto infeasible = [](const NonlinearResult& x) { return x.status == SolveStatus::kInfeasible; };
    bool take_out;
    if (IsUsable(r.status) && IsUsable(out.status)) take_out = out.objective < r.objective;
    else if (IsUsable(out.status) && infeasible(r)) take_out = true;
    else if (IsUsable(r.status) && infeasible(out)) take_out = false;
    else take_out = IsUsable(r.status) || infeasible(r);  // report the branch that failed
    if (take_out) r = std::move(out);
    response.details["follower_out"] = take_out && IsUsable(r.status);
    r.iterations = iterations;
    r.seconds = seconds;
  }
  response.solve = r;
  if (!IsUsable(r.status)) return response;

  const double q = std::max(0.0, r.y[0]);
  response.details["quantity"] = q;
  if (follower >= 0) {
    const double qf = std::max(0.0, r.y[1]);
    response.details["follower"] = model.firms[follower].name;
    response.details["follower_quantity"] = qf;
    response.details["anticipated_price"] = model.Price(s->TotalExcept(firm_, follower) + q + qf);
  }
  response.value = -r.objective;  // the profit the firm expects
  response.move = std::make_shared<QuantityMove>(firm_, name, now, q);
  return response;
}

Schema FirmPlayer::ParamSchema() {
  Schema s;
  s.String("firm", "the firm of the model this player controls (\"\": the player's name)")
      .Default("");
  return s;
}

std::unique_ptr<PluginObject> FirmPlayer::Create(const CreateContext& ctx) {
  const MarketGame& game = RequireMarket(ctx);
  const std::string given = ctx.params.GetString("firm");
  const std::string key = given.empty() ? "name" : "firm";
  const std::string firm_name = given.empty() ? ctx.params.GetString("name") : given;
  const int firm = game.model().FirmIndex(firm_name);
  if (firm < 0)
    throw ctx.params.Error(key, "no firm '" + Printable(firm_name) + "' in the model (firms: " +
                                    FirmList(game.model()) + ")");
  game.NoteController(firm, ctx.params, key);
  return std::make_unique<FirmPlayer>(
      std::static_pointer_cast<const MarketGame>(ctx.game), firm);
}

}  // namespace gig::markets
