// A leader of a game (stackelberg over a game node) on a toy game worked out
// by hand: the state is (x, y) on two lines; a follower plays y = x/2 + 1 in
// a nash game of its own; the leader values (x, y) as
// −(x − 3)² − (y − 2)², so after the follower's play its value is
// v(x) = −(x − 3)² − (x/2 − 1)² = −1.25x² + 7x − 10, maximal at x = 2.8.
// Also: a decision that breaks the game's rules is refused loudly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include "gig/concept.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/game_node.h"
#include "gig/leader_decisions.h"
#include "gig/move_rules.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "gig/state_perturbation.h"
#include "line_game.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing::Line;
using testing::Shift;

double V(double x) { return -(x - 3) * (x - 3) - (x / 2 - 1) * (x / 2 - 1); }

// y ← x/2 + 1 (its best response in one move).
class Follower : public Player {
 public:
  Response BestResponse(const State& s, const std::vector<std::shared_ptr<const Action>>&,
                        Solver&) override {
    const auto& v = dynamic_cast<const Line&>(s).v;
    Response r;
    r.move = std::make_shared<Shift>(1, v[0] / 2 + 1 - v[1]);
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
};

// Decides x: from a list (finite) or in [0, 6] (continuous).
class Leader : public Player, public FiniteDecisions, public ContinuousDecisions, public CertifiableValue {
 public:
  explicit Leader(std::vector<double> choices) : choices_(std::move(choices)) {}
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&, Solver&) override {
    Response r;
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
  std::vector<std::shared_ptr<const Move>> Decisions(const State& s) const override {
    std::vector<std::shared_ptr<const Move>> out;
    for (double x : choices_) out.push_back(To(s, x));
    return out;
  }
  Box Bounds(const State&) const override { return {{0.0}, {6.0}}; }
  std::vector<double> Current(const State& s) const override { return {dynamic_cast<const Line&>(s).v[0]}; }
  std::shared_ptr<const Move> MoveTo(const State& s, const std::vector<double>& x) const override {
    return To(s, x[0]);
  }
  double ValueAt(const State& s, const FollowerResponse*) const override {
    const auto& v = dynamic_cast<const Line&>(s).v;
    return -(v[0] - 3) * (v[0] - 3) - (v[1] - 2) * (v[1] - 2);
  }

 private:
  static std::shared_ptr<const Move> To(const State& s, double x) {
    return std::make_shared<Shift>(0, x - dynamic_cast<const Line&>(s).v[0]);
  }
  std::vector<double> choices_;
};

struct Alone : SubgameConcept {
  Response Respond(const PlayerNode& p, const State& s, Solver& solver) override {
    return p.player->BestResponse(s, {}, solver);
  }
};

struct NoSolver : ConicSolver {
  SolveResult Solve(const ConvexProgram&) override { return {}; }
};

const Registry& TheRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

std::shared_ptr<PluginObject> Concept(const std::string& yaml) {
  Document doc = LoadDocumentString("c: " + yaml, "<test>");
  SlotSection slot = ValidateSlot(TheRegistry(), kind::kConcept, doc.root["c"], "c", doc.source, "concept");
  return CreateFromSlot<PluginObject>(TheRegistry(), kind::kConcept, slot, nullptr);
}

// The leader, its stackelberg concept and its follower game.
PlayerNode LeaderOverGame(std::shared_ptr<Player> leader, const std::string& stackelberg) {
  auto game = std::make_shared<GameNode>();
  game->path = "game.players[0].anticipates.follower";
  game->dynamics = std::dynamic_pointer_cast<DynamicsConcept>(
      Concept("{concept: nash, schedule: {tolerance: 1e-12, max_steps: 10}}"));
  game->solver = std::make_shared<NoSolver>();
  PlayerNode f = ComposePlayer("F", 1, std::make_shared<Follower>());
  f.subgame = std::make_shared<Alone>();
  game->players.push_back(std::move(f));
  PlayerNode node = ComposePlayer("L", 1, std::move(leader));
  node.subgame = std::dynamic_pointer_cast<SubgameConcept>(Concept(stackelberg));
  node.follower_game = game;
  return node;
}

TEST(LeadGame, EnumerationPicksTheBestDecisionAfterTheGamesPlay) {
  const std::vector<double> choices{0, 1, 2, 3, 4};
  PlayerNode node = LeaderOverGame(std::make_shared<Leader>(choices), "{concept: stackelberg, response: enumerate}");
  Line state({0.5, -1.0});
  NoSolver solver;
  const Response r = node.subgame->Respond(node, state, solver);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal);
  // Brute force: the best of v over the choices, the first on ties.
  std::size_t best = 0;
  for (std::size_t i = 1; i < choices.size(); ++i)
    if (V(choices[i]) > V(choices[best])) best = i;
  const Json& sub = r.details["subgame"];
  EXPECT_EQ(sub["chosen"], best);
  EXPECT_NEAR(r.value, V(choices[best]), 1e-12);
  ASSERT_EQ(sub["values"].size(), choices.size());
  for (std::size_t i = 0; i < choices.size(); ++i) EXPECT_NEAR(sub["values"][i].get<double>(), V(choices[i]), 1e-12);
  // The move is the decision and the follower's play: applied, it is the equilibrium.
  r.move->ApplyTo(state);
  EXPECT_NEAR(state.v[0], choices[best], 1e-12);
  EXPECT_NEAR(state.v[1], choices[best] / 2 + 1, 1e-12);
}

TEST(LeadGame, TiesGoToTheFirstDecision) {
  // v(2) = v(3.6) = −1: the first listed wins.
  PlayerNode node = LeaderOverGame(std::make_shared<Leader>(std::vector<double>{3.6, 2.0}),
                                   "{concept: stackelberg, response: enumerate}");
  ASSERT_NEAR(V(2.0), V(3.6), 1e-12);
  Line state({0.0, 0.0});
  NoSolver solver;
  const Response r = node.subgame->Respond(node, state, solver);
  EXPECT_EQ(r.details["subgame"]["chosen"], 0);
}

TEST(LeadGame, LocalSearchFindsTheMaximiserOfAQuadraticValue) {
  PlayerNode node = LeaderOverGame(std::make_shared<Leader>(std::vector<double>{}),
                                   "{concept: stackelberg, response: local}");
  for (double start : {0.0, 1.0, 5.5, 6.0}) {
    Line state({start, 0.0});
    NoSolver solver;
    const Response r = node.subgame->Respond(node, state, solver);
    ASSERT_EQ(r.solve.status, SolveStatus::kOptimal);
    EXPECT_NEAR(r.details["subgame"]["chosen"][0].get<double>(), 2.8, 1e-9) << "from " << start;
    EXPECT_NEAR(r.value, V(2.8), 1e-12);
  }
}

// Its solve fails whenever x is above `limit`.
class FailingAbove : public Follower {
 public:
  explicit FailingAbove(double limit) : limit_(limit) {}
  Response BestResponse(const State& s, const std::vector<std::shared_ptr<const Action>>& a,
                        Solver& solver) override {
    Response r = Follower::BestResponse(s, a, solver);
    if (dynamic_cast<const Line&>(s).v[0] > limit_) {
      r.move = nullptr;
      r.solve.status = SolveStatus::kFailed;
    }
    return r;
  }

 private:
  double limit_;
};

TEST(LeadGame, ADecisionWhoseGameFailsIsNeverChosenAndAllFailingIsAFailure) {
  const std::vector<double> choices{1, 3, 4};  // 3 is the best, but its play fails
  PlayerNode node = LeaderOverGame(std::make_shared<Leader>(choices), "{concept: stackelberg, response: enumerate}");
  node.follower_game->players[0].player = std::make_shared<FailingAbove>(2.5);
  Line state({0.0, 0.0});
  NoSolver solver;
  Response r = node.subgame->Respond(node, state, solver);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal);
  EXPECT_EQ(r.details["subgame"]["chosen"], 0);
  EXPECT_TRUE(r.details["subgame"]["values"][1].is_null());
  EXPECT_TRUE(r.details["subgame"]["values"][2].is_null());
  EXPECT_NEAR(r.value, V(1.0), 1e-12);

  node.follower_game->players[0].player = std::make_shared<FailingAbove>(-1.0);
  r = node.subgame->Respond(node, state, solver);
  EXPECT_EQ(r.solve.status, SolveStatus::kFailed);
  EXPECT_EQ(r.move, nullptr);  // the leader stays
  EXPECT_NE(r.solve.solver_message.find("had solver failures"), std::string::npos) << r.solve.solver_message;
}

// A coordination game with two equilibria, y = (1, 1) and (−1, −1): each of
// its players takes the sign of the other's coordinate.
class SignOf : public Player, public StateControl {
 public:
  SignOf(int mine, int other, std::string part) : mine_(mine), other_(other), part_(std::move(part)) {}
  Response BestResponse(const State& s, const std::vector<std::shared_ptr<const Action>>&, Solver&) override {
    const auto& v = dynamic_cast<const Line&>(s).v;
    Response r;
    r.move = std::make_shared<Shift>(mine_, (v[other_] >= 0 ? 1.0 : -1.0) - v[mine_]);
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
  std::vector<std::string> Controls() const override { return {part_}; }

 private:
  int mine_, other_;
  std::string part_;
};

// Odd seeds start the coordination game at (−0.5, −0.5), even ones at (0.5, 0.5).
struct SeedSign : StatePerturbation {
  std::unique_ptr<State> PerturbedState(const State& s, const std::vector<std::string>& parts,
                                        std::uint64_t seed, double) const override {
    seen = parts;
    auto out = std::make_unique<Line>(dynamic_cast<const Line&>(s));
    out->v[1] = out->v[2] = seed % 2 ? -0.5 : 0.5;
    return out;
  }
  mutable std::vector<std::string> seen;
};

// x = 0 is worth 5y, x = 1 is worth 1.5 + 0.5y: from (0.1, 0.1) the dynamics
// reach y = 1, so dynamics and optimistic choose x = 0 (5 > 2), pessimistic
// x = 1 (min(2, 1) = 1 > min(5, −5) = −5).
class Chooser : public Player, public FiniteDecisions, public CertifiableValue {
 public:
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&, Solver&) override {
    Response r;
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
  std::vector<std::shared_ptr<const Move>> Decisions(const State& s) const override {
    const double x = dynamic_cast<const Line&>(s).v[0];
    return {std::make_shared<Shift>(0, 0.0 - x), std::make_shared<Shift>(0, 1.0 - x)};
  }
  double ValueAt(const State& s, const FollowerResponse*) const override {
    const auto& v = dynamic_cast<const Line&>(s).v;
    return v[0] < 0.5 ? 5 * v[1] : 1.5 + 0.5 * v[1];
  }
};

TEST(LeadGame, SelectionRangesOverTheEquilibriaFromPerturbedStarts) {
  static SeedSign perturbation;
  const auto run = [&](const std::string& selection) {
    PlayerNode node = LeaderOverGame(std::make_shared<Chooser>(),
                                     "{concept: stackelberg, response: enumerate" + selection + "}");
    node.follower_game->players.clear();
    for (auto [mine, other, part] : {std::tuple{1, 2, "a"}, std::tuple{2, 1, "b"}}) {
      PlayerNode f = ComposePlayer(part, 1, std::make_shared<SignOf>(mine, other, part));
      f.subgame = std::make_shared<Alone>();
      node.follower_game->players.push_back(std::move(f));
    }
    node.follower_game->perturbation = &perturbation;
    Line state({0.5, 0.1, 0.1});
    NoSolver solver;
    Response r = node.subgame->Respond(node, state, solver);
    r.move->ApplyTo(state);
    return std::make_pair(r, state);
  };
  const auto [dynamics, after_dynamics] = run("");
  EXPECT_EQ(dynamics.details["subgame"]["chosen"], 0);
  EXPECT_DOUBLE_EQ(dynamics.value, 5.0);
  const auto [optimistic, after_optimistic] = run(", selection: optimistic, starts: 2");
  EXPECT_EQ(optimistic.details["subgame"]["chosen"], 0);
  EXPECT_DOUBLE_EQ(optimistic.value, 5.0);
  const auto [pessimistic, after_pessimistic] = run(", selection: pessimistic, starts: 2");
  EXPECT_EQ(pessimistic.details["subgame"]["chosen"], 1);
  EXPECT_DOUBLE_EQ(pessimistic.value, 1.0);
  EXPECT_EQ(pessimistic.details["subgame"]["starts"].size(), 3u);  // the state and 2 perturbations
  EXPECT_EQ(perturbation.seen, (std::vector<std::string>{"a", "b"}));
  // Whatever it evaluated, the game is realised by its dynamics from the state.
  EXPECT_DOUBLE_EQ(after_pessimistic.v[0], 1.0);
  EXPECT_DOUBLE_EQ(after_pessimistic.v[1], 1.0);
}

// x may not exceed 3.5 (a rule of the toy game).
struct AtMostThreeAndAHalf : MoveRules {
  std::string MoveViolation(const State& before, const Move& move, const Json&,
                            const std::vector<std::string>&) const override {
    std::unique_ptr<State> after = before.Clone();
    move.ApplyTo(*after);
    return dynamic_cast<const Line&>(*after).v[0] > 3.5 ? "x above 3.5" : "";
  }
};

TEST(LeadGame, ADecisionThatBreaksTheGamesRulesIsReportedLoudly) {
  static const AtMostThreeAndAHalf rules;
  std::shared_ptr<Player> checked =
      WithMoveRules(std::make_shared<Leader>(std::vector<double>{1, 4}), rules, Json::object(), {});
  const auto* decisions = dynamic_cast<const FiniteDecisions*>(checked.get());
  ASSERT_NE(decisions, nullptr);
  Line state({0.0, 0.0});
  try {
    decisions->Decisions(state);
    FAIL() << "a decision to x = 4 was offered without complaint";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x above 3.5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gig
