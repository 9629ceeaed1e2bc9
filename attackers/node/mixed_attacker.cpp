#include "mixed_attacker.h"

namespace gig::mas {

MixedAttacker::MixedAttacker(std::shared_ptr<const Model> model, RobotTargets robots,
                             TargetSpec links, AttackCosts costs, double budget, RemovalSearch search)
    : NetworkAttacker(std::move(model), std::move(robots), true, "mixed-exact"),
      links_(std::move(links)),
      costs_(costs),
      budget_(budget),
      search_(search) {}

CostedGraph MixedAttacker::CostedGraphOf(const MasState& state, const NetworkOf& net) const {
  CostedGraph g;
  g.graph = GraphOf(net);
  g.graph.link_candidates = links_.Candidates(model(), net.weights, net.is_protected);
  const auto& links = model().links();
  g.link_cost.reserve(links.size());
  for (const Link& l : links)
    g.link_cost.push_back(costs_.Link(l, (state.positions().row(l.i) - state.positions().row(l.j)).norm()));
  g.robot_cost.assign(static_cast<std::size_t>(model().num_robots()), costs_.per_robot);
  g.budget = budget_;
  return g;
}

std::vector<std::shared_ptr<const Action>> MixedAttacker::Actions(const State& state) const {
  const MasState& s = AsMas(state);
  const CostedGraph g = CostedGraphOf(s, StateNetwork(model(), s));
  std::vector<std::shared_ptr<const Action>> out;
  const long count = ForEachFeasibleAttack(g, kMaxListedAttacks,
                                           [&](const AttackSet& a) { out.push_back(MakeAttack(a)); });
  if (count > kMaxListedAttacks) throw TooManyActions(count);
  return out;
}

AttackResponse MixedAttacker::BestResponse(const State& state) const {
  const MasState& s = AsMas(state);
  const NetworkOf net = StateNetwork(model(), s);
  const CostedGraph g = CostedGraphOf(s, net);
  const MixedResult r = ExactMixedAttack(g, search_);
  Json d = Json::object();
  d["method"] = std::string("exact, ") + ToString(search_);
  d["budget"] = r.budget;
  d["cost"] = r.cost;
  d["candidates"] = r.candidates;
  d["sets_evaluated"] = r.sets_evaluated;
  if (search_ == RemovalSearch::kBranchAndBound) {
    d["subtrees_pruned"] = r.sets_pruned_at;
    d["bound_evaluations"] = r.bound_evaluations;
  }
  return Respond(net, r.attack, r.eigen_solves, d);
}

Schema MixedAttacker::ParamSchema() {
  Schema s;
  s.Double("budget", "the total cost the attacker may spend on links and robots").Default(1.0).Min(0.0);
  AddCostParams(s);
  AddTargetsParam(s);
  AddRobotTargetParams(s);
  s.Enum("search", {"branch-and-bound", "enumerate"},
         "how the best attack is found: branch and bound over the cost knapsack, or every "
         "feasible set")
      .Default("branch-and-bound");
  return s;
}

std::unique_ptr<PluginObject> MixedAttacker::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "mixed-exact");
  TargetSpec links = ParseTargets(ctx.params, "targets", game.model());
  RobotTargets robots = ParseRobotTargets(ctx.params, game.model());
  const AttackCosts costs = ParseCosts(ctx.params, true, robots.count() > 0);
  const RemovalSearch search = ctx.params.GetString("search") == "enumerate"
                                   ? RemovalSearch::kEnumerate
                                   : RemovalSearch::kBranchAndBound;
  return std::make_unique<MixedAttacker>(game.shared_model(), std::move(robots), std::move(links),
                                         costs, ctx.params.GetDouble("budget"), search);
}

}  // namespace gig::mas
