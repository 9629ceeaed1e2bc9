// Attackers of the MAS game that remove robots, one correct and the others
// wrong in the ways a new node attacker goes wrong, so that the attacker kit
// (gig/testing/attacker_kit.h) is seen to hold each to its declaration:
//   test-robot-exact           the correct one: declares robots valued by the
//                              remaining network, and removes the `budget`
//                              robots (none of its protected_robots) whose
//                              loss leaves the least λ₂, by enumeration;
//   test-zero-robot-attacker   declares robots, removes the first candidates
//                              and reports λ₂ = 0 for every removal;
//   test-isolating-robot-attacker
//                              declares robots and removes them, but values
//                              the removal as λ₂ with the robots still there,
//                              their links cut (isolated vertices: 0);
//   test-links-for-robot-attacker
//                              declares robots but cuts every link of the
//                              robots instead (a LinkCut), valued as above;
//   test-undeclared-robot-attacker
//                              declares links (the jammer's default) but
//                              removes robots, valued correctly;
//   test-unprotecting-robot-attacker
//                              test-robot-exact that ignores protected_robots;
//   test-poor-robot-attacker   valued rightly, but removes the robots whose
//                              loss leaves the most λ₂ (worse than greedy);
//   test-own-rule-robot-attacker
//                              declares robots valued by its own rule (""),
//                              and reports 0.125 for every removal;
// and a player (for `gig verify`):
//   test-isolating-operator    stays, and its program values every attack it
//                              anticipates at 0, as if a removed robot were
//                              an isolated vertex, whatever its follower says.
#include <algorithm>
#include <limits>
#include <memory>
#include <set>

#include "gig/attacker.h"
#include "gig/mas/attack.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"
#include "gig/player.h"
#include "gig/plugin.h"

namespace {

using namespace gig;

enum class Fault { kNone, kZero, kIsolating, kLinksInstead, kUndeclared, kUnprotecting, kPoor, kOwnRule };

// Every `size`-subset of `items`, in lexicographic order.
std::vector<std::vector<int>> Subsets(const std::vector<int>& items, int size) {
  std::vector<std::vector<int>> out;
  const int n = static_cast<int>(items.size());
  if (size > n || size <= 0) return out;
  std::vector<int> at(size);
  for (int k = 0; k < size; ++k) at[k] = k;
  while (true) {
    std::vector<int> subset;
    for (int k : at) subset.push_back(items[k]);
    out.push_back(subset);
    int k = size - 1;
    while (k >= 0 && at[k] == n - size + k) --k;
    if (k < 0) return out;
    ++at[k];
    for (int q = k + 1; q < size; ++q) at[q] = at[q - 1] + 1;
  }
}

class RobotAttacker : public Attacker, public ActionEvaluation {
 public:
  RobotAttacker(std::shared_ptr<const mas::MasGame> game, int budget, std::set<int> protected_robots,
                Fault fault)
      : game_(std::move(game)), budget_(budget), protected_(std::move(protected_robots)), fault_(fault) {}

  FollowerProperties Properties() const override {
    FollowerProperties p = Attacker::Properties();
    if (fault_ != Fault::kUndeclared) p.action = mas::AttackDeclaration(false, true);
    if (fault_ == Fault::kOwnRule) p.action.value_rule.clear();
    return p;
  }

  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override {
    std::vector<std::shared_ptr<const Action>> out;
    for (const auto& robots : Subsets(Candidates(state), budget_)) out.push_back(Make(state, robots));
    return out;
  }

  AttackResponse BestResponse(const State& state) const override {
    AttackResponse r;
    r.value = std::numeric_limits<double>::infinity();
    for (const auto& robots : Subsets(Candidates(state), budget_)) {
      auto action = Make(state, robots);
      const double v = ValueAfter(state, *action);
      // The poor one keeps the removal that leaves the most.
      if (fault_ == Fault::kPoor ? (!r.action || v > r.value) : v < r.value) r.value = v, r.action = action;
    }
    return r;
  }

  double ValueAfter(const State& state, const Action& action) const override {
    const auto& attack = dynamic_cast<const mas::NetworkAttack&>(action);
    const mas::Model& model = game_->model();
    const mas::NetworkOf network = mas::StateNetwork(model, mas::AsMas(state));
    switch (fault_) {
      case Fault::kZero:
        return 0.0;
      case Fault::kOwnRule:
        return 0.125;
      case Fault::kIsolating:
      case Fault::kLinksInstead: {
        // The robots' links cut, the robots kept: isolated vertices.
        std::vector<int> cut = attack.links();
        for (int r : Targets(action))
          for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
            if (model.links()[k].i == r || model.links()[k].j == r) cut.push_back(k);
        return mas::Lambda2Without(model, network, cut);
      }
      default: {
        // The robots that remain and the links between them: the Laplacian
        // without the removed robots' links, restricted to the others (a
        // lost robot is gone, not an isolated vertex).
        const auto gone = [&](int r) {
          return std::find(attack.robots().begin(), attack.robots().end(), r) != attack.robots().end();
        };
        std::vector<int> remaining;
        for (int r : network.alive)
          if (!gone(r)) remaining.push_back(r);
        std::vector<bool> removed = network.removed;
        for (std::size_t k = 0; k < model.links().size(); ++k)
          if (gone(model.links()[k].i) || gone(model.links()[k].j)) removed[k] = true;
        return mas::AlgebraicConnectivity(
            mas::Laplacian(model.num_robots(), model.links(), network.weights, removed), remaining);
      }
    }
  }

 private:
  // The robots it may remove: alive, and not protected unless it ignores that.
  std::vector<int> Candidates(const State& state) const {
    std::vector<int> out;
    for (int r : mas::StateNetwork(game_->model(), mas::AsMas(state)).alive)
      if (fault_ == Fault::kUnprotecting || !protected_.count(r)) out.push_back(r);
    if (fault_ == Fault::kZero && static_cast<int>(out.size()) > budget_) out.resize(budget_);
    return out;
  }

  // The robots an action stands for (for kLinksInstead, kept in the description).
  std::vector<int> Targets(const Action& action) const {
    const auto& attack = dynamic_cast<const mas::NetworkAttack&>(action);
    if (fault_ != Fault::kLinksInstead) return attack.robots();
    return action.ToJson().get<std::vector<int>>();
  }

  std::shared_ptr<const Action> Make(const State& state, const std::vector<int>& robots) const {
    if (fault_ != Fault::kLinksInstead)
      return std::make_shared<mas::NetworkAttack>(std::vector<int>{}, robots, Json(robots));
    // Every link of the robots still in the state's network.
    const mas::Model& model = game_->model();
    const mas::NetworkOf network = mas::StateNetwork(model, mas::AsMas(state));
    std::vector<int> links;
    for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
      for (int r : robots)
        if ((model.links()[k].i == r || model.links()[k].j == r) && !network.removed[k] &&
            (links.empty() || links.back() != k))
          links.push_back(k);
    return std::make_shared<mas::LinkCut>(links, Json(robots));
  }

  std::shared_ptr<const mas::MasGame> game_;
  int budget_;
  std::set<int> protected_;
  Fault fault_;
};

class Stay : public Move {
 public:
  void ApplyTo(State&) const override {}
  double Size() const override { return 0.0; }
  Json ToJson() const override { return Json::object(); }
};

class IsolatingOperator : public Player, public CertifiableValue {
 public:
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&,
                        Solver&) override {
    Response r;
    r.move = std::make_shared<Stay>();
    r.value = 0.0;  // its program's α: every anticipated removal as an isolated vertex
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
  double ValueAt(const State&, const FollowerResponse* reply) const override {
    return reply ? reply->value : 0.0;
  }
};

PluginSpec Spec(const char* name, Fault fault) {
  PluginSpec spec;
  spec.name = name;
  spec.kind = kind::kFollower;
  spec.version = "1.0.0";
  spec.summary = "a test attacker that removes robots";
  spec.schema.Int("budget", "robots to remove").Default(1).Min(1);
  spec.schema.ListOfScalars("protected_robots", ParamType::kString, "robots it may not remove");
  spec.factory = [fault](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
    auto game = std::dynamic_pointer_cast<const mas::MasGame>(ctx.game);
    if (!game) throw PluginError("the robot attackers need the mas-connectivity game");
    std::set<int> protected_robots;
    if (ctx.params.Has("protected_robots"))
      for (int r : game->ResolveRobots(ctx.params, "protected_robots")) protected_robots.insert(r);
    return std::make_unique<RobotAttacker>(game, ctx.params.GetInt("budget"),
                                           std::move(protected_robots), fault);
  };
  return spec;
}

Manifest BuildManifest() {
  Manifest m;
  m.library = "gig-test-robot-attackers";
  m.plugins.push_back(Spec("test-robot-exact", Fault::kNone));
  m.plugins.push_back(Spec("test-zero-robot-attacker", Fault::kZero));
  m.plugins.push_back(Spec("test-isolating-robot-attacker", Fault::kIsolating));
  m.plugins.push_back(Spec("test-links-for-robot-attacker", Fault::kLinksInstead));
  m.plugins.push_back(Spec("test-undeclared-robot-attacker", Fault::kUndeclared));
  m.plugins.push_back(Spec("test-unprotecting-robot-attacker", Fault::kUnprotecting));
  m.plugins.push_back(Spec("test-poor-robot-attacker", Fault::kPoor));
  m.plugins.push_back(Spec("test-own-rule-robot-attacker", Fault::kOwnRule));
  PluginSpec player;
  player.name = "test-isolating-operator";
  player.kind = kind::kPlayer;
  player.version = "1.0.0";
  player.summary = "stays; its program values every anticipated attack at 0";
  player.factory = [](const CreateContext&) -> std::unique_ptr<PluginObject> {
    return std::make_unique<IsolatingOperator>();
  };
  m.plugins.push_back(std::move(player));
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
