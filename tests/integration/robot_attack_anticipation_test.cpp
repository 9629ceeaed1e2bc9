// An operator (mas-operator) anticipating an attacker that removes ψ robots,
// by `anticipation: enumerate` and `scenarios`, against two truths computed
// apart from its robust program:
//   - every ψ-robot removal's program on its own (one attack block, built
//     and solved separately): the robust α is at most the least of them, and
//     equal when the worst removal's own best move is robust;
//   - at the move the operator returns, the least λ₂ over every removal of
//     the linearised network that remains (a Laplacian and an eigen-solve
//     written here): α is that value (it is feasible, and no greater).
//   - every removal's own best move (from its separate program), valued
//     against every removal: none is more robust than the operator's α.
// On case 1 (examples/paper/case1.yaml) and on networks of `gig generate mas`.
// The attacker is a small plugin of this test (every ψ-robot removal as a
// NetworkAttack, valued by the network that remains), and node-exact; a
// follower declaring anything else is refused at composition, naming its key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "gig/attacker.h"
#include "gig/engine.h"
#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/mas/operator_program.h"
#include "gig/solver.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using mas::AsMas;
using mas::Model;

// Every `size`-subset of `items`, in lexicographic order.
void ForEachSubset(const std::vector<int>& items, int size,
                   const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> chosen;
  std::function<void(std::size_t)> grow = [&](std::size_t from) {
    if (static_cast<int>(chosen.size()) == size) return visit(chosen);
    for (std::size_t k = from; k < items.size(); ++k) {
      chosen.push_back(items[k]);
      grow(k + 1);
      chosen.pop_back();
    }
  };
  grow(0);
}

// The test's robot attacker: every removal of `budget` robots still there,
// as a NetworkAttack; its value is λ₂ of the network that remains. It
// declares what `declaration` says (to be refused when that is wrong).
class EveryRobotRemoval : public Attacker, public ActionEvaluation {
 public:
  EveryRobotRemoval(std::shared_ptr<const Model> model, int budget, ActionDeclaration declared)
      : model_(std::move(model)), budget_(budget), declared_(std::move(declared)) {}
  FollowerProperties Properties() const override {
    FollowerProperties p = Attacker::Properties();
    p.action = declared_;
    return p;
  }
  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override {
    std::vector<std::shared_ptr<const Action>> out;
    ForEachSubset(mas::StateNetwork(*model_, AsMas(state)).alive, budget_,
                  [&](const std::vector<int>& robots) {
                    Json ids = Json::array();
                    for (int r : robots) ids.push_back(model_->robot_ids()[r]);
                    out.push_back(std::make_shared<mas::NetworkAttack>(
                        std::vector<int>{}, robots, Json{{"robots", ids}}));
                  });
    return out;
  }
  double ValueAfter(const State& state, const Action& action) const override {
    const auto& attack = dynamic_cast<const mas::NetworkAttack&>(action);
    return mas::Lambda2AfterAttack(*model_, mas::StateNetwork(*model_, AsMas(state)), attack.links(),
                                   attack.robots());
  }
  AttackResponse BestResponse(const State& state) const override {
    AttackResponse best;
    best.value = std::numeric_limits<double>::infinity();
    for (const auto& a : Actions(state)) {
      const double v = ValueAfter(state, *a);
      ++best.evaluations;
      if (v < best.value) {
        best.value = v;
        best.action = a;
      }
    }
    return best;
  }

 private:
  std::shared_ptr<const Model> model_;
  int budget_;
  ActionDeclaration declared_;
};

const Registry& RegistryWithRobotAttacker() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    Schema s;
    s.Int("budget", "ψ: robots removed").Default(1).Min(1);
    s.Enum("declares", {"robots", "own-rule", "other-items"},
           "what it declares: the truth, its own value rule, or items the MAS game has not")
        .Default("robots");
    PluginSpec spec;
    spec.name = "test-robot-removal";
    spec.kind = kind::kFollower;
    spec.version = "1.0.0";
    spec.summary = "every removal of ψ robots (a test's)";
    spec.schema = s;
    spec.interface_version = Follower::kInterfaceVersion;
    spec.factory = [](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
      const auto& game = mas::AsMasGame(ctx.game, "test-robot-removal");
      ActionDeclaration d = mas::AttackDeclaration(false, true);
      const std::string declares = ctx.params.GetString("declares");
      if (declares == "own-rule") d.value_rule = "";
      if (declares == "other-items") d.items = {"robots", "batteries"};
      return std::make_unique<EveryRobotRemoval>(game.shared_model(),
                                                 ctx.params.GetInt("budget"), d);
    };
    Manifest m;
    m.library = "robot-attack-anticipation-test";
    m.plugins.push_back(std::move(spec));
    r->AddStatic(m, "static:robot_attack_anticipation_test");
    return r;
  }();
  return *registry;
}

// `config` (a document's text) with every player anticipating `attacker` (the
// test's, or node-exact) by `anticipation`, with `budget` robots and (the
// test's) declaration `declares`.
Document WithRobotAttacker(const std::string& config, const std::string& anticipation, int budget,
                           const std::string& declares = "robots",
                           const std::string& attacker = "test-robot-removal") {
  YAML::Node root = YAML::Load(config);
  for (YAML::Node player : root["game"]["players"]) {
    YAML::Node anticipates;
    anticipates["concept"] = "stackelberg";
    anticipates["anticipation"] = anticipation;
    anticipates["follower"]["plugin"] = attacker;
    anticipates["follower"]["budget"] = budget;
    if (attacker == "test-robot-removal") anticipates["follower"]["declares"] = declares;
    player["anticipates"] = anticipates;
  }
  return LoadDocumentString(YAML::Dump(root), "<robot attack test>");
}

// λ₂ of the Laplacian of `weights` on the links among `robots` (model
// indices), written from L = D − A.
double Lambda2Among(const Model& model, const Eigen::VectorXd& weights, const std::vector<int>& robots) {
  const int n = static_cast<int>(robots.size());
  if (n < 2) return 0.0;
  std::vector<int> row(model.num_robots(), -1);
  for (int a = 0; a < n; ++a) row[robots[a]] = a;
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < model.links().size(); ++k) {
    const int a = row[model.links()[k].i], b = row[model.links()[k].j];
    if (a < 0 || b < 0) continue;
    const double w = weights(static_cast<Eigen::Index>(k));
    l(a, a) += w;
    l(b, b) += w;
    l(a, b) -= w;
    l(b, a) -= w;
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(l, Eigen::EigenvaluesOnly).eigenvalues()(1);
}

// Linearised weights w′ = f(Z) + f′(Z)(Z′ − Z), Z′ = Z + 2(δᵢ − δⱼ)ᵀ(xᵢ − xⱼ),
// for a displacement of every robot (n×3).
Eigen::VectorXd Linearised(const Model& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& d) {
  Eigen::VectorXd w(model.links().size());
  for (std::size_t k = 0; k < model.links().size(); ++k) {
    const int i = model.links()[k].i, j = model.links()[k].j;
    const Eigen::RowVector3d dx = x.row(i) - x.row(j);
    const double z = dx.squaredNorm();
    const double dz = 2.0 * (d.row(i) - d.row(j)).dot(dx);
    w(static_cast<Eigen::Index>(k)) = model.weight().Value(z) + model.weight().Derivative(z) * dz;
  }
  return w;
}

struct Measured {
  double max_scenarios_vs_enumerate = 0.0;  // |α(scenarios) − α(enumerate)|
  double max_at_move = 0.0;                 // |α − min λ₂ of what remains at the move|
  double max_above_separate = 0.0;          // α − min over removals of α of that removal alone
  double max_gap_to_separate = 0.0;         // min over removals of α alone − α
  double max_separate_move_above = -1.0;    // a removal's own best move's robust λ₂ − α
  int solves = 0;
  int checked = 0;         // players × budgets
  int strictly_below = 0;  // of which α < min α alone − 1e-6 (a max–min below the min–max)
};

// Every player of `config` anticipating ψ-robot removals: α by enumerate and
// by scenarios, against the two truths of the file's head.
void CheckEveryPlayer(const std::string& config, int budget, Measured& out,
                      const std::string& attacker = "test-robot-removal") {
  const Registry& registry = RegistryWithRobotAttacker();
  Composition enumerate =
      Compose(registry, WithRobotAttacker(config, "enumerate", budget, "robots", attacker));
  Composition scenarios =
      Compose(registry, WithRobotAttacker(config, "scenarios", budget, "robots", attacker));
  const auto& game = dynamic_cast<const mas::MasGame&>(*enumerate.game);
  const Model& model = game.model();
  const std::unique_ptr<State> start = enumerate.game->InitialState();
  const Eigen::MatrixXd& x = AsMas(*start).positions();
  const YAML::Node root = YAML::Load(config);
  ConicSolver& solver = AsConic(*enumerate.solver);
  for (std::size_t p = 0; p < enumerate.players.size(); ++p) {
    const PlayerNode& node = enumerate.players[p];
    SCOPED_TRACE("player " + node.name + ", ψ = " + std::to_string(budget));
    const Response by_all = node.subgame->Respond(node, *start, *enumerate.solver);
    const Response by_scenarios =
        scenarios.players[p].subgame->Respond(scenarios.players[p], *start, *scenarios.solver);
    ASSERT_TRUE(IsUsable(by_all.solve.status)) << by_all.solve.solver_message;
    ASSERT_TRUE(IsUsable(by_scenarios.solve.status)) << by_scenarios.solve.solver_message;
    const double alpha = by_all.value;
    // Robots removed, not isolated: no removal here disconnects what remains,
    // so the robust λ₂ is no solver zero (an isolated vertex would make it one).
    EXPECT_GT(alpha, 1e-6);
    EXPECT_FALSE(by_all.details.contains("degenerate"));
    out.max_scenarios_vs_enumerate =
        std::max(out.max_scenarios_vs_enumerate, std::abs(by_scenarios.value - alpha));
    EXPECT_NEAR(by_scenarios.value, alpha, 1e-6);

    // The problem of this player, as its config says.
    mas::OperatorProblem problem;
    problem.model = &model;
    problem.positions = x;
    for (const std::string& id : node.control->Controls())
      problem.controlled.push_back(static_cast<int>(
          std::find(model.robot_ids().begin(), model.robot_ids().end(), id) - model.robot_ids().begin()));
    const YAML::Node params = root["game"]["players"][p];
    problem.max_move = params["max_move"] ? params["max_move"].as<double>() : 0.2;
    problem.formulation = params["formulation"] && params["formulation"].as<std::string>() == "paper"
                              ? mas::Formulation::kPaper
                              : mas::Formulation::kLinearized;

    // At the returned move: the least λ₂ over removals of what remains.
    const auto* move = dynamic_cast<const mas::Displacement*>(by_all.move.get());
    ASSERT_NE(move, nullptr);
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(model.num_robots(), 3);
    for (std::size_t q = 0; q < move->robots().size(); ++q)
      d.row(move->robots()[q]) = move->deltas().row(static_cast<Eigen::Index>(q));
    const Eigen::VectorXd w = Linearised(model, x, d);
    std::vector<int> everyone(model.num_robots());
    for (int r = 0; r < model.num_robots(); ++r) everyone[r] = r;
    std::vector<std::vector<int>> remainders;  // per removal, the robots that remain
    ForEachSubset(everyone, budget, [&](const std::vector<int>& removed) {
      std::vector<int> remaining;
      for (int r : everyone)
        if (std::find(removed.begin(), removed.end(), r) == removed.end()) remaining.push_back(r);
      remainders.push_back(std::move(remaining));
    });
    // The least λ₂ over every removal at a move of the player's robots (the
    // controlled robots' rows of `moved`, in the order of `robots`).
    const auto worst_at = [&](const std::vector<int>& robots, const Eigen::MatrixXd& moved) {
      Eigen::MatrixXd full = Eigen::MatrixXd::Zero(model.num_robots(), 3);
      for (std::size_t q = 0; q < robots.size(); ++q)
        full.row(robots[q]) = moved.row(static_cast<Eigen::Index>(q));
      const Eigen::VectorXd weights = Linearised(model, x, full);
      double worst = std::numeric_limits<double>::infinity();
      for (const auto& remaining : remainders) worst = std::min(worst, Lambda2Among(model, weights, remaining));
      return worst;
    };
    const double at_move = worst_at(move->robots(), move->deltas());
    double separate = std::numeric_limits<double>::infinity();
    double best_separate_move = -std::numeric_limits<double>::infinity();
    ForEachSubset(everyone, budget, [&](const std::vector<int>& removed) {
      mas::OperatorProblem alone = problem;
      alone.attacks = {mas::AnticipatedAttack({}, removed)};
      const mas::OperatorProgram built = mas::BuildOperatorProgram(alone);
      const SolveResult s = solver.Solve(built.program);
      ASSERT_TRUE(IsUsable(s.status)) << s.solver_message;
      ++out.solves;
      separate = std::min(separate, s.y(0));
      // That removal's own best move, against every removal.
      best_separate_move =
          std::max(best_separate_move, worst_at(problem.controlled, mas::DisplacementFromSolution(built, s.y)));
    });
    out.max_at_move = std::max(out.max_at_move, std::abs(alpha - at_move));
    EXPECT_NEAR(alpha, at_move, 1e-6);
    out.max_above_separate = std::max(out.max_above_separate, alpha - separate);
    out.max_gap_to_separate = std::max(out.max_gap_to_separate, separate - alpha);
    EXPECT_LE(alpha, separate + 1e-6);
    // No removal's own best move is more robust than the operator's.
    out.max_separate_move_above = std::max(out.max_separate_move_above, best_separate_move - alpha);
    EXPECT_LE(best_separate_move, alpha + 1e-6);
    if (separate - alpha > 1e-6) ++out.strictly_below;
    ++out.checked;
  }
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Report(const char* what, const Measured& m) {
  std::printf("%s: |scenarios − enumerate| ≤ %.2e, |α − min λ₂ at the move| ≤ %.2e, "
              "α − min α alone ≤ %.2e, min α alone − α ≤ %.2e (below by more than 1e-6 in %d of "
              "%d), a removal's own move's robust λ₂ − α ≤ %.2e (%d separate solves)\n",
              what, m.max_scenarios_vs_enumerate, m.max_at_move, m.max_above_separate,
              m.max_gap_to_separate, m.strictly_below, m.checked, m.max_separate_move_above, m.solves);
}

// Three networks of `gig generate mas` (8 robots in two layers), as text.
std::vector<std::string> GeneratedNetworks() {
  static const std::vector<std::string> texts = [] {
    const std::string dir = TempDir("robot-attack-anticipation");
    std::vector<std::string> out;
    for (int seed : {3, 5, 8}) {
      const std::string file = dir + "/net" + std::to_string(seed) + ".yaml";
      const CommandResult made =
          RunGig("generate mas --seed " + std::to_string(seed) +
                 " --layers 2 --robots 3,5 --box [0,0,3,3] --min_distance 0.8 --cross_min_distance 1.0"
                 " --links disk:3 --budget 1 --formulation linearized --max_steps 1 -o " + file);
      EXPECT_EQ(made.status, 0) << made.output;
      out.push_back(ReadText(file));
    }
    return out;
  }();
  return texts;
}

TEST(RobotAttackAnticipation, Case1OperatorsAgainstEveryRemovalOfOneAndTwoRobots) {
  const std::string config = ReadText(ExamplePath("paper/case1.yaml"));
  Measured m;
  for (int budget : {1, 2}) CheckEveryPlayer(config, budget, m);
  Report("case 1", m);
}

TEST(RobotAttackAnticipation, GeneratedNetworksAgainstEveryRemovalOfOneAndTwoRobots) {
  Measured m;
  for (const std::string& config : GeneratedNetworks())
    for (int budget : {1, 2}) CheckEveryPlayer(config, budget, m);
  Report("generated", m);
}

// The same with the exact robot attacker (node-exact, attackers/node) as the
// follower the operators anticipate.
TEST(RobotAttackAnticipation, NodeExactOnCase1AndGeneratedNetworks) {
  Measured m;
  for (int budget : {1, 2})
    CheckEveryPlayer(ReadText(ExamplePath("paper/case1.yaml")), budget, m, "node-exact");
  for (const std::string& config : GeneratedNetworks())
    for (int budget : {1, 2}) CheckEveryPlayer(config, budget, m, "node-exact");
  Report("node-exact", m);
}

TEST(RobotAttackAnticipation, AFollowerThatDeclaresOtherActionsOrItsOwnValueIsRefused) {
  const std::string config = ReadText(ExamplePath("paper/case1.yaml"));
  for (const char* declares : {"own-rule", "other-items"}) {
    SCOPED_TRACE(declares);
    try {
      Compose(RegistryWithRobotAttacker(), WithRobotAttacker(config, "enumerate", 1, declares));
      ADD_FAILURE() << "composed";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("game.players[0].anticipates.follower.plugin"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr("remaining-network"));
    }
  }
  // What it may declare composes.
  EXPECT_NO_THROW(Compose(RegistryWithRobotAttacker(), WithRobotAttacker(config, "enumerate", 1)));
}

}  // namespace
}  // namespace gig::testing
