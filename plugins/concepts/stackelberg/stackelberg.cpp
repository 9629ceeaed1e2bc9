#include "stackelberg/stackelberg.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "gig/error.h"
#include "stackelberg/lead_game.h"
#include "stackelberg/reaction.h"

namespace gig::concepts {
namespace {

// A working set of follower actions, without repeats (actions are compared
// by their JSON description, which names what they do).
class WorkingSet {
 public:
  bool Add(const std::shared_ptr<const Action>& a) {
    if (!a || !keys_.insert(a->ToJson().dump()).second) return false;
    actions_.push_back(a);
    return true;
  }
  bool Contains(const Action& a) const { return keys_.count(a.ToJson().dump()) > 0; }
  const std::vector<std::shared_ptr<const Action>>& actions() const { return actions_; }

 private:
  std::set<std::string> keys_;
  std::vector<std::shared_ptr<const Action>> actions_;
};

}  // namespace

Response Stackelberg::Respond(const PlayerNode& leader, const State& state, Solver& solver) {
  if (leader.follower_game) {
    const bool local = response_ == GameResponse::kLocal ||
                       (response_ == GameResponse::kByDecisions && !leader.finite_decisions);
    LeadOptions options = lead_;
    options.local = local;
    options.own = response_ == GameResponse::kPlugin;
    options.tolerance = tolerance_;
    options.max_rounds = max_rounds_;
    return LeadGame(leader, state, options, &solver);
  }
  if (anticipation_ == Anticipation::kReaction) {
    const auto reaction = AnticipateReaction(leader.follower ? &*leader.follower : nullptr, state);
    Response r = leader.player->BestResponse(state, reaction, solver);
    r.details["anticipated_actions"] = reaction.size();
    return r;
  }
  if (!leader.follower) return leader.player->BestResponse(state, {}, solver);
  if (!leader.follower->action_set)  // composition checks this; a direct caller may not
    throw Error("stackelberg: the follower has no finite action set to anticipate; use "
                "anticipation: reaction");
  return anticipation_ == Anticipation::kEnumerate ? Enumerate(leader, state, solver)
                                                   : GenerateScenarios(leader, state, solver);
}

Response Stackelberg::Enumerate(const PlayerNode& leader, const State& state, Solver& solver) {
  const std::vector<std::shared_ptr<const Action>> anticipated =
      leader.follower->action_set->Actions(state);
  Response r = leader.player->BestResponse(state, anticipated, solver);
  r.details["anticipated_actions"] = anticipated.size();
  return r;
}

Response Stackelberg::GenerateScenarios(const PlayerNode& leader, const State& state,
                                        Solver& solver) {
  const Follower& follower = *leader.follower->follower;
  WorkingSet working;
  const FollowerResponse now = follower.BestResponse(state);
  long evaluations = now.evaluations;
  working.Add(now.action);
  int warm = 0;
  for (const auto& a : binding_) warm += working.Add(a) ? 1 : 0;

  Response r;
  std::unique_ptr<State> anticipated;  // the state the last candidate anticipates
  int rounds = 0;
  bool settled = false;
  double worst = 0.0;  // the follower's value at the last candidate
  double seconds = 0.0;
  long iterations = 0;
  while (rounds < max_rounds_) {
    ++rounds;
    r = leader.player->BestResponse(state, working.actions(), solver);
    seconds += r.solve.seconds;
    iterations += r.solve.iterations;
    if (!IsUsable(r.solve.status)) break;
    if (!r.robust) {  // e.g. a recovery move: no worst case to check
      settled = true;
      break;
    }
    anticipated = AnticipatedStateOf(leader.anticipation_model, state, r);
    const FollowerResponse reply = follower.BestResponse(*anticipated);
    evaluations += reply.evaluations;
    worst = reply.value;
    const double slack = tolerance_ * std::max(1.0, std::abs(r.value));
    if (reply.value >= r.value - slack) {
      settled = true;
      break;
    }
    // The reply beats the leader's value, yet it is already in the working
    // set: the value exceeds that action's own constraint by the solver's
    // inaccuracy, and a new round would solve the same program. Settled to
    // solver accuracy; the gap is recorded.
    if (!working.Add(reply.action)) {
      settled = true;
      r.details["scenario_solver_gap"] = r.value - reply.value;
      break;
    }
  }
  r.solve.seconds = seconds;
  r.solve.iterations = iterations;
  if (IsUsable(r.solve.status) && !settled) {
    // Not robust against every action: a failure, and the leader stays.
    r.move = ScaledOrStay(r.move, 0.0);
    r.solve.status = SolveStatus::kIterationLimit;
    r.solve.solver_message = "scenario generation did not settle in " + std::to_string(rounds) +
                             " rounds: the follower's best reply (" + std::to_string(worst) +
                             ") is below the leader's value (" + std::to_string(r.value) + ")";
  }

  // Keep the actions that bind at this optimum as the next call's warm
  // start (a follower that cannot evaluate given actions gets none).
  binding_.clear();
  const ActionEvaluation* evaluation = leader.follower->evaluation;
  if (evaluation && IsUsable(r.solve.status) && r.robust && anticipated) {
    const double near = 1e-6 * std::max(1.0, std::abs(r.value));
    for (const auto& a : working.actions())
      if (evaluation->ValueAfter(*anticipated, *a) <= r.value + near) binding_.push_back(a);
  }
  r.details["anticipated_actions"] = working.actions().size();
  r.details["scenario_rounds"] = rounds;
  r.details["scenario_warm_start"] = warm;
  r.details["follower_evaluations"] = evaluations;
  r.details["follower_value"] = worst;
  return r;
}

Schema Stackelberg::ParamSchema() {
  Schema s;
  s.Enum("anticipation", {"scenarios", "enumerate", "reaction"},
         "how the follower's actions are anticipated: scenarios = cutting-set scenario "
         "generation; enumerate = all of them at once; reaction = its best response as a "
         "function of the leader's (continuous followers)")
      .Default("scenarios");
  s.Double("tolerance",
           "scenarios: stop when the follower's best reply is within this (relative to "
           "max(1, |value|)) of the leader's value")
      .Default(1e-7)
      .Min(0.0, true);
  s.Int("max_rounds", "scenarios: the most solves per response; more is a recorded failure")
      .Default(50)
      .Min(1);
  // No defaults: absent, they are not echoed (runs of followers that are
  // plugins record exactly what they always did).
  s.Enum("response", {"enumerate", "local", "plugin"},
         "a follower that is a game: enumerate = try every decision the leader lists; local = "
         "search its continuous decision; plugin = the leader's plugin computes its decision "
         "(gig::SubgameDecision) (absent: enumerate when the leader lists decisions, else local)");
  s.Enum("selection", {"dynamics", "pessimistic", "optimistic"},
         "a follower that is a game: which of its equilibria the leader evaluates; dynamics = "
         "the one its dynamics reaches from the state after the decision; pessimistic "
         "(optimistic) = the worst (best) for the leader of those reached from that state and "
         "from `starts` perturbations of the game's players' parts (absent: dynamics)");
  s.Int("starts", "pessimistic, optimistic: perturbed starts per decision (absent: 4)").Min(1).Max(1000);
  s.Double("scale", "pessimistic, optimistic: how far a start moves, in the game's units (absent: 0.5)")
      .Min(0.0, true);
  s.Int("seed", "pessimistic, optimistic: start k uses seed + k, the same for every decision (absent: 1)")
      .Min(0);
  return s;
}

std::unique_ptr<PluginObject> Stackelberg::Create(const CreateContext& ctx) {
  const std::string mode = ctx.params.GetString("anticipation");
  const Anticipation a = mode == "enumerate" ? Anticipation::kEnumerate
                         : mode == "reaction" ? Anticipation::kReaction
                                              : Anticipation::kScenarios;
  LeadOptions lead;
  if (ctx.params.Has("selection")) {
    const std::string selection = ctx.params.GetString("selection");
    lead.selection = selection == "pessimistic" ? Selection::kPessimistic
                     : selection == "optimistic" ? Selection::kOptimistic
                                                 : Selection::kDynamics;
  }
  for (const char* key : {"starts", "scale", "seed"})
    if (ctx.params.Has(key) && lead.selection == Selection::kDynamics)
      throw ctx.params.Error(key, std::string(key) + " applies to selection: pessimistic or optimistic");
  if (ctx.params.Has("starts")) lead.starts = ctx.params.GetInt("starts");
  if (ctx.params.Has("scale")) lead.scale = ctx.params.GetDouble("scale");
  if (ctx.params.Has("seed")) lead.seed = static_cast<std::uint64_t>(ctx.params.GetInt("seed"));
  const GameResponse response = !ctx.params.Has("response") ? GameResponse::kByDecisions
                            : ctx.params.GetString("response") == "local"  ? GameResponse::kLocal
                            : ctx.params.GetString("response") == "plugin" ? GameResponse::kPlugin
                                                                           : GameResponse::kEnumerate;
  return std::make_unique<Stackelberg>(a, ctx.params.GetDouble("tolerance"),
                                       ctx.params.GetInt("max_rounds"), response, lead);
}

}  // namespace gig::concepts
