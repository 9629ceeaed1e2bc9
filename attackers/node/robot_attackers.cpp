#include "robot_attackers.h"

#include "cut_search.h"

namespace gig::mas {

RobotAttacker::RobotAttacker(std::shared_ptr<const Model> model, RobotTargets robots, int budget,
                             bool greedy, RemovalSearch search, bool report_gap, std::string plugin)
    : NetworkAttacker(std::move(model), std::move(robots), false, std::move(plugin)),
      budget_(budget),
      greedy_(greedy),
      search_(search),
      report_gap_(report_gap) {}

FollowerProperties RobotAttacker::Properties() const {
  FollowerProperties p = NetworkAttacker::Properties();
  p.exact = !greedy_;
  return p;
}

std::vector<std::shared_ptr<const Action>> RobotAttacker::Actions(const State& state) const {
  const AttackGraph g = GraphOf(StateNetwork(model(), AsMas(state)));
  const int k = std::min<int>(budget_, static_cast<int>(g.robot_candidates.size()));
  const long count = Binomial(static_cast<long>(g.robot_candidates.size()), k);
  if (count > kMaxListedAttacks) throw TooManyActions(count);
  std::vector<std::shared_ptr<const Action>> out;
  ForEachSubset(g.robot_candidates, k, [&](const std::vector<int>& s) {
    out.push_back(MakeAttack(AttackSet{{}, s}));
  });
  return out;
}

AttackResponse RobotAttacker::BestResponse(const State& state) const {
  const NetworkOf net = StateNetwork(model(), AsMas(state));
  AttackGraph g = GraphOf(net);
  if (!greedy_) {
    std::lock_guard<std::mutex> lock(last_mutex_);
    g.hint = last_robots_;
  }
  const RemovalResult r = greedy_ ? GreedyRobotRemoval(g, budget_) : ExactRobotRemoval(g, budget_, search_);
  if (!greedy_) {
    std::lock_guard<std::mutex> lock(last_mutex_);
    last_robots_ = r.attack.robots;
  }
  Json d = Json::object();
  d["method"] = greedy_ ? std::string("greedy") : std::string("exact, ") + ToString(search_);
  d["budget"] = r.budget;
  d["removed"] = r.removed;
  d["candidates"] = r.candidates;
  if (r.removed < r.budget) d["budget_lowered"] = true;
  if (!greedy_) {
    d["subsets"] = r.subsets;
    d["subsets_evaluated"] = r.subsets_evaluated;
    if (search_ == RemovalSearch::kBranchAndBound) {
      d["subsets_pruned"] = r.subsets_pruned;
      d["bound_evaluations"] = r.bound_evaluations;
    }
  }
  long solves = r.eigen_solves;
  if (greedy_ && report_gap_) {
    const RemovalResult exact = ExactRobotRemoval(g, budget_);
    d["exact_value"] = exact.value;
    d["exact_attack"] = MakeAttack(exact.attack)->ToJson();
    d["gap"] = r.value - exact.value;
    solves += exact.eigen_solves;
  }
  return Respond(net, r.attack, solves, d);
}

namespace {

void AddRobotAttackerParams(Schema& s) {
  s.Int("budget", "ψ: how many robots the attacker removes").Default(1).Min(0);
  AddRobotTargetParams(s);
}

struct RobotParams {
  int budget = 1;
  RobotTargets robots;
};

RobotParams ParseRobotParams(const CreateContext& ctx, const MasGame& game) {
  RobotParams p;
  p.robots = ParseRobotTargets(ctx.params, game.model());
  p.budget = ctx.params.GetInt("budget");
  if (p.budget > p.robots.count())
    throw ctx.params.Error("budget", "expected an integer ≤ " + std::to_string(p.robots.count()) +
                                         " (the robots that may be removed: in 'layers' and "
                                         "'robots', not in 'protected_robots'), got " +
                                         std::to_string(p.budget));
  return p;
}

}  // namespace

Schema RobotAttacker::ExactSchema() {
  Schema s;
  AddRobotAttackerParams(s);
  s.Enum("search", {"branch-and-bound", "enumerate"},
         "how the best robots are found: branch and bound with spectral bounds, or every ψ-subset")
      .Default("branch-and-bound");
  return s;
}

Schema RobotAttacker::GreedySchema() {
  Schema s;
  AddRobotAttackerParams(s);
  s.Bool("report_gap", "also compute the exact attack and record the gap to it").Default(false);
  return s;
}

std::unique_ptr<PluginObject> RobotAttacker::CreateExact(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "node-exact");
  RobotParams p = ParseRobotParams(ctx, game);
  const RemovalSearch search = ctx.params.GetString("search") == "enumerate"
                                   ? RemovalSearch::kEnumerate
                                   : RemovalSearch::kBranchAndBound;
  return std::make_unique<RobotAttacker>(game.shared_model(), std::move(p.robots), p.budget, false,
                                         search, false, "node-exact");
}

std::unique_ptr<PluginObject> RobotAttacker::CreateGreedy(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "node-greedy");
  RobotParams p = ParseRobotParams(ctx, game);
  return std::make_unique<RobotAttacker>(game.shared_model(), std::move(p.robots), p.budget, true,
                                         RemovalSearch::kBranchAndBound,
                                         ctx.params.GetBool("report_gap"), "node-greedy");
}

}  // namespace gig::mas
