// The plugins node-exact, node-greedy and mixed-exact as a leader sees them:
// on random 3-layer models in states with jammed links, lost robots and
// hardened links, each best response's value is λ₂ of what remains, by the
// test's own construction of that network (own weights, own Laplacian, own
// eigen-solver) from the returned action; it is the least over Actions()
// valued by ValueAfter; nothing gone, protected or unaffordable is attacked;
// declarations, descriptions and the keys' errors are as documented.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"
#include "mixed_attacker.h"
#include "random_networks.h"
#include "robot_attackers.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

// The paper's weight δ^((c₁ − d)/(c₁ − c₂)) of squared distance d, written out.
class PaperWeight : public WeightFunction {
 public:
  double Value(double d) const override { return std::pow(0.1, (2.0 - d) / (2.0 - 6.0)); }
  double Derivative(double d) const override { return Value(d) * std::log(0.1) / 4.0; }
};

std::shared_ptr<const Model> ModelOf(const testing::RandomNetwork& g) {
  const int layers = 1 + *std::max_element(g.layer.begin(), g.layer.end());
  std::vector<Layer> ls(static_cast<std::size_t>(layers));
  std::vector<std::string> ids;
  for (int l = 0; l < layers; ++l) ls[l] = Layer{"l" + std::to_string(l), 1.2 * l, 0.1, {}};
  for (int r = 0; r < g.n; ++r) {
    ls[g.layer[r]].robots.push_back(r);
    ids.push_back(ls[g.layer[r]].name + "." + std::to_string(ls[g.layer[r]].robots.size()));
  }
  std::vector<Link> links = g.links;
  for (std::size_t k = 0; k < links.size(); k += 7) links[k].is_protected = true;  // some protected
  return std::make_shared<Model>(ls, ids, g.positions, links, 0.1, std::make_shared<PaperWeight>());
}

// A state with a jammed link, a lost robot and a hardened link.
MasState DamagedState(const Model& m, std::mt19937& rng) {
  MasState s(m.initial_positions());
  s.jammed().insert(static_cast<int>(rng() % m.links().size()));
  s.failed().insert(static_cast<int>(rng() % m.num_robots()));
  s.hardened().insert(static_cast<int>(rng() % m.links().size()));
  return s;
}

// The network the state leaves, built here: own weights, lost robots absent.
AttackGraph OwnGraph(const Model& m, const MasState& s, std::vector<Link>& links) {
  links = m.links();
  AttackGraph g;
  g.num_robots = m.num_robots();
  g.links = &links;
  g.weights.resize(static_cast<Eigen::Index>(links.size()));
  for (std::size_t k = 0; k < links.size(); ++k) {
    const double d = (s.positions().row(links[k].i) - s.positions().row(links[k].j)).squaredNorm();
    const bool gone = s.jammed().count(static_cast<int>(k)) || s.failed().count(links[k].i) ||
                      s.failed().count(links[k].j);
    g.weights(static_cast<Eigen::Index>(k)) = gone ? 0.0 : std::pow(0.1, (2.0 - d) / (2.0 - 6.0));
  }
  for (int r = 0; r < m.num_robots(); ++r)
    if (!s.failed().count(r)) g.present.push_back(r);
  return g;
}

RobotTargets AllRobots(const Model& m, std::vector<int> guarded = {}) {
  RobotTargets t;
  t.allowed.assign(static_cast<std::size_t>(m.num_robots()), true);
  for (int r : guarded) t.allowed[static_cast<std::size_t>(r)] = false;
  t.protected_robots = guarded;
  return t;
}

TEST(RobotAttackers, ValueIsTheRemainingNetworkOfTheReturnedRobotsAndTheLeastOverTheActions) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 12; ++trial) {
    const testing::RandomNetwork net = testing::MakeRandomNetwork(rng, trial % 4, 7, 14);
    const auto model = ModelOf(net);
    const MasState state = DamagedState(*model, rng);
    const int guarded = static_cast<int>(rng() % model->num_robots());
    const int budget = 1 + trial % 3;
    const RobotAttacker exact(model, AllRobots(*model, {guarded}), budget, false,
                              RemovalSearch::kBranchAndBound, false, "node-exact");
    const RobotAttacker greedy(model, AllRobots(*model, {guarded}), budget, true,
                               RemovalSearch::kBranchAndBound, true, "node-greedy");
    SCOPED_TRACE("trial " + std::to_string(trial));
    const AttackResponse e = exact.BestResponse(state), g = greedy.BestResponse(state);
    const auto& attack = dynamic_cast<const NetworkAttack&>(*e.action);
    EXPECT_TRUE(attack.links().empty());
    ASSERT_EQ(static_cast<int>(attack.robots().size()), budget);
    for (int r : attack.robots()) {
      EXPECT_FALSE(state.failed().count(r)) << "a lost robot removed again";
      EXPECT_NE(r, guarded) << "a protected robot removed";
    }
    std::vector<Link> links;
    const AttackGraph own = OwnGraph(*model, state, links);
    EXPECT_NEAR(e.value, testing::ReferenceRemaining(own, {}, attack.robots()), 1e-9);
    const auto& ga = dynamic_cast<const NetworkAttack&>(*g.action);
    EXPECT_NEAR(g.value, testing::ReferenceRemaining(own, {}, ga.robots()), 1e-9);
    EXPECT_GE(g.value, e.value - 1e-12);
    EXPECT_NEAR(g.details["gap"].get<double>(), g.value - e.value, 1e-9);
    // The least over every action, each valued by ValueAfter.
    double least = std::numeric_limits<double>::infinity();
    for (const auto& a : exact.Actions(state)) least = std::min(least, exact.ValueAfter(state, *a));
    EXPECT_NEAR(e.value, least, 1e-9);
    // The description names the robots.
    ASSERT_TRUE(e.action->ToJson().contains("robots"));
    EXPECT_EQ(e.action->ToJson()["robots"].size(), attack.robots().size());
    EXPECT_EQ(e.action->ToJson()["robots"][0].get<std::string>(),
              model->robot_ids()[static_cast<std::size_t>(attack.robots()[0])]);
  }
}

TEST(RobotAttackers, DeclareRobotsValuedByTheRemainingNetworkAndGreedyIsNotExact) {
  std::mt19937 rng(5);
  const auto model = ModelOf(testing::MakeRandomNetwork(rng, 0, 8, 8));
  const RobotAttacker exact(model, AllRobots(*model), 1, false, RemovalSearch::kEnumerate, false, "node-exact");
  const RobotAttacker greedy(model, AllRobots(*model), 1, true, RemovalSearch::kBranchAndBound, false, "node-greedy");
  EXPECT_EQ(exact.Properties().action.items, std::vector<std::string>{kRobotsItem});
  EXPECT_EQ(exact.Properties().action.value_rule, kRemainingNetworkRule);
  EXPECT_TRUE(exact.Properties().exact);
  EXPECT_FALSE(greedy.Properties().exact);
  EXPECT_TRUE(exact.Properties().minimises_leader_value);
}

TEST(RobotAttackers, RefuseToListMoreActionsThanTheLimitAndSaySo) {
  std::mt19937 rng(6);
  const auto model = ModelOf(testing::MakeRandomNetwork(rng, 2, 40, 40));
  const RobotAttacker exact(model, AllRobots(*model), 5, false, RemovalSearch::kBranchAndBound, false,
                            "node-exact");  // C(40, 5) = 658,008 actions
  try {
    exact.Actions(MasState(model->initial_positions()));
    FAIL() << "expected a refusal";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("658008 actions"));
    EXPECT_THAT(e.what(), HasSubstr("anticipation: scenarios"));
  }
}

TEST(MixedAttacker, ValueIsTheLeastOverEveryAffordableSetAndTheActionFitsTheBudget) {
  std::mt19937 rng(123);
  int robots_won = 0, links_won = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const testing::RandomNetwork net = testing::MakeRandomNetwork(rng, trial % 4, 6, 9);
    const auto model = ModelOf(net);
    const MasState state = DamagedState(*model, rng);
    AttackCosts costs;
    costs.per_link = 0.6;
    costs.cross_layer = 1.1;
    costs.per_length = 0.2;
    costs.per_robot = 1.3 + 0.2 * (trial % 3);
    const double budget = 1.0 + 0.5 * (trial % 4);
    const MixedAttacker attacker(model, AllRobots(*model), TargetSpec(TargetSet::kAll), costs, budget,
                                 RemovalSearch::kBranchAndBound);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(attacker.Properties().action.items, (std::vector<std::string>{kLinksItem, kRobotsItem}));
    const AttackResponse r = attacker.BestResponse(state);
    const auto& attack = dynamic_cast<const NetworkAttack&>(*r.action);
    std::vector<Link> links;
    const AttackGraph own = OwnGraph(*model, state, links);
    EXPECT_NEAR(r.value, testing::ReferenceRemaining(own, attack.links(), attack.robots()), 1e-9);
    double cost = 0.0;
    const std::vector<bool> guarded = ProtectedLinks(*model, state);
    for (int k : attack.links()) {
      const Link& l = model->links()[static_cast<std::size_t>(k)];
      cost += costs.Link(l, (state.positions().row(l.i) - state.positions().row(l.j)).norm());
      EXPECT_FALSE(guarded[static_cast<std::size_t>(k)]) << "a protected link cut";
      EXPECT_FALSE(state.jammed().count(k)) << "a jammed link cut again";
    }
    for (int v : attack.robots()) {
      cost += costs.per_robot;
      EXPECT_FALSE(state.failed().count(v));
    }
    EXPECT_LE(cost, budget + 1e-9);
    EXPECT_NEAR(r.details["cost"].get<double>(), cost, 1e-12);
    double least = std::numeric_limits<double>::infinity();
    for (const auto& a : attacker.Actions(state)) least = std::min(least, attacker.ValueAfter(state, *a));
    EXPECT_NEAR(r.value, least, 1e-9);
    // The description: links as id pairs, robots as ids.
    const Json d = r.action->ToJson();
    ASSERT_TRUE(d.contains("links") && d.contains("robots"));
    EXPECT_EQ(d["links"].size(), attack.links().size());
    robots_won += !attack.robots().empty();
    links_won += !attack.links().empty();
  }
  EXPECT_GT(robots_won + links_won, 0);
}

// The keys' errors, by the schema and the parsers, each naming its key path.
std::string ErrorOf(const std::string& yaml, const Model& model) {
  const std::string path = "game.players[0].anticipates.follower";
  try {
    const Params p(Validate(YAML::Load(yaml), MixedAttacker::ParamSchema(), path, {}), path, {});
    ParseCosts(p, true, ParseRobotTargets(p, model).count() > 0);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MixedAttacker, RefusesNegativeNonFiniteAndFreeCostsAndUnknownRobotsNamingTheKey) {
  std::mt19937 rng(8);
  const auto model = ModelOf(testing::MakeRandomNetwork(rng, 0, 8, 8));
  EXPECT_THAT(ErrorOf("{costs: {per_link: -1}}", *model), HasSubstr("costs.per_link"));
  EXPECT_THAT(ErrorOf("{costs: {per_robot: .inf}}", *model), HasSubstr("costs.per_robot"));
  EXPECT_THAT(ErrorOf("{costs: {cross_layer: .nan}}", *model), HasSubstr("costs.cross_layer"));
  EXPECT_THAT(ErrorOf("{costs: {per_link: 0}}", *model), HasSubstr("costs.per_link"));
  EXPECT_THAT(ErrorOf("{costs: {per_link: 0}}", *model), HasSubstr("would cost 0"));
  EXPECT_EQ(ErrorOf("{costs: {per_link: 0, per_length: 2}}", *model), "");  // a cost per length
  EXPECT_THAT(ErrorOf("{costs: {per_robot: 0}}", *model), HasSubstr("costs.per_robot"));
  EXPECT_EQ(ErrorOf("{costs: {per_robot: 0}, robots: none}", *model), "");  // robots never taken
  EXPECT_THAT(ErrorOf("{budget: -2}", *model), HasSubstr("follower.budget"));
  EXPECT_THAT(ErrorOf("{protected_robots: [zz.1]}", *model), HasSubstr("protected_robots[0]"));
  EXPECT_THAT(ErrorOf("{layers: [l0, nope]}", *model), HasSubstr("layers[1]"));
  EXPECT_THAT(ErrorOf("{robots: [l0.1], protected_robots: [l0.1]}", *model),
              HasSubstr("protected_robots[0]"));
  EXPECT_THAT(ErrorOf("{robots: [l1.1], layers: [l0]}", *model), HasSubstr("robots[0]"));
}

TEST(RobotTargetSelection, LayersRobotsAndProtectedRobotsSelectTheCandidates) {
  std::mt19937 rng(9);
  const auto model = ModelOf(testing::MakeRandomNetwork(rng, 0, 9, 9));
  const std::string path = "f";
  auto parse = [&](const std::string& yaml) {
    const Params p(Validate(YAML::Load(yaml), RobotAttacker::ExactSchema(), path, {}), path, {});
    return ParseRobotTargets(p, *model);
  };
  std::vector<int> all(static_cast<std::size_t>(model->num_robots()));
  std::iota(all.begin(), all.end(), 0);
  const RobotTargets layer1 = parse("{layers: [l1], protected_robots: [l1.2]}");
  std::vector<int> expected;
  for (int r : model->layers()[1].robots)
    if (model->robot_ids()[static_cast<std::size_t>(r)] != "l1.2") expected.push_back(r);
  EXPECT_EQ(layer1.Candidates(all), expected);
  EXPECT_EQ(parse("{robots: [l0.1, l1.1]}").Candidates(all),
            (std::vector<int>{model->FindRobot("l0.1"), model->FindRobot("l1.1")}));
  EXPECT_TRUE(parse("{robots: none}").Candidates(all).empty());
}

}  // namespace
}  // namespace gig::mas
