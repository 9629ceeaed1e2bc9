// The nash plugin's step safeguard on a toy game worked out by hand:
// coordinates on a line, each player pushing its own coordinate up by a fixed
// step; the game's value peaks at a known point, so which steps are kept,
// halved or refused follows from arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "catch_config_error.h"
#include "gig/attacker.h"
#include "gig/concept.h"
#include "gig/config.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "line_game.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing::Line;
using testing::Shift;

double Sum(const State& s) {
  double t = 0;
  for (double x : dynamic_cast<const Line&>(s).v) t += x;
  return t;
}

// Value −|Σv − peak|: highest when the coordinates sum to `peak`.
class Peak : public Game {
 public:
  explicit Peak(double peak) : peak_(peak) {}
  std::unique_ptr<State> InitialState() const override { return nullptr; }
  Json Describe(const State&) const override { return Json::object(); }
  Json DescribeModel() const override { return Json::object(); }
  std::vector<std::pair<std::string, double>> Columns(const State&) const override { return {}; }
  std::string ValueName() const override { return "value"; }
  double Value(const State& s) const override { return -std::abs(Sum(s) - peak_); }

 private:
  double peak_;
};

// An attacker whose best response leaves the value −|Σv − peak| (the game's
// own value is then irrelevant to the safeguard).
class PeakAttacker : public Attacker {
 public:
  explicit PeakAttacker(double peak) : peak_(peak) {}
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override { return {}; }
  AttackResponse BestResponse(const State& s) const override {
    AttackResponse r;
    r.value = -std::abs(Sum(s) - peak_);
    return r;
  }

 private:
  double peak_;
};

class Pusher : public Player {
 public:
  Pusher(int mine, double step) : mine_(mine), step_(step) {}
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&,
                        Solver&) override {
    Response r;
    r.move = std::make_shared<Shift>(mine_, step_);
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }

 private:
  int mine_;
  double step_;
};

struct Alone : SubgameConcept {
  Response Respond(const PlayerNode& p, const State& s, Solver& solver) override {
    return p.player->BestResponse(s, {}, solver);
  }
};

struct NoSolver : ConicSolver {
  SolveResult Solve(const ConvexProgram&) override { return {}; }
};

struct Log : RunObserver {
  void OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) override {
    values[step] = dynamic_cast<const Line&>(state).v;
    for (const auto& m : moves)
      if (!m.skipped) guard[step][m.player] = m.safeguard;
  }
  std::map<int, std::vector<double>> values;
  std::map<int, std::map<std::string, Json>> guard;
};

const Registry& TheRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

std::shared_ptr<DynamicsConcept> MakeNash(const std::string& schedule,
                                          std::shared_ptr<const Game> game) {
  Document doc = LoadDocumentString("game: {concept: nash, schedule: " + schedule + "}", "<test>");
  SlotSection slot = ValidateSlot(TheRegistry(), kind::kConcept, doc.root["game"], "game",
                                  doc.source, "concept");
  return std::dynamic_pointer_cast<DynamicsConcept>(
      CreateFromSlot<PluginObject>(TheRegistry(), kind::kConcept, slot, std::move(game)));
}

PlayerNode Node(const std::string& name, int mine, double step,
                std::shared_ptr<Attacker> follower = nullptr) {
  PlayerNode node = ComposePlayer(name, 1, std::make_shared<Pusher>(mine, step));
  node.subgame = std::make_shared<Alone>();
  if (follower) node.follower = ComposeFollower(std::move(follower), "peak");
  return node;
}

TEST(Safeguard, KeepsImprovingStepsHalvesOvershootsAndRefusesTheRest) {
  // Peak at 2.3, steps of +1 from 0: 0→1→2 improve; from 2 the full step
  // (3: −0.7) and no halving is worse than −0.3 except 2.5 (−0.2): shrunk
  // once. From 2.5 (−0.2): 3.5, 3, 2.75, 2.625, 2.5625 are all worse → the
  // player stays, and with nothing changed over its period the run stops.
  auto nash = MakeNash("{max_steps: 20, tolerance: 1.0e-9, safeguard: true, safeguard_halvings: 4}",
                       std::make_shared<Peak>(2.3));
  std::vector<PlayerNode> players{Node("A", 0, 1.0)};
  Line state({0.0});
  NoSolver solver;
  Log log;
  RunOutcome out = nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_DOUBLE_EQ(log.values[1][0], 1.0);
  EXPECT_DOUBLE_EQ(log.values[2][0], 2.0);
  EXPECT_DOUBLE_EQ(log.values[3][0], 2.5);
  EXPECT_DOUBLE_EQ(state.v[0], 2.5);
  EXPECT_EQ(log.guard[1]["A"]["outcome"], "accepted");
  EXPECT_EQ(log.guard[3]["A"]["outcome"], "shrunk");
  EXPECT_EQ(log.guard[3]["A"]["halvings"], 1);
  EXPECT_DOUBLE_EQ(log.guard[3]["A"]["factor"].get<double>(), 0.5);
  EXPECT_NEAR(log.guard[3]["A"]["full_step_after"].get<double>(), -0.7, 1e-12);
  EXPECT_EQ(log.guard[4]["A"]["outcome"], "rejected");
  EXPECT_EQ(log.guard[4]["A"]["halvings"], 4);
  EXPECT_NEAR(log.guard[4]["A"]["robust_after"].get<double>(), -0.2, 1e-12);
  EXPECT_TRUE(out.converged);
  EXPECT_EQ(out.steps, 4);  // the refusal left step 4 equal to step 3: a fixed point
}

TEST(Safeguard, WithoutItTheSameRunOvershoots) {
  auto nash = MakeNash("{max_steps: 4}", std::make_shared<Peak>(2.3));
  std::vector<PlayerNode> players{Node("A", 0, 1.0)};
  Line state({0.0});
  NoSolver solver;
  Log log;
  nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_DOUBLE_EQ(state.v[0], 4.0);
  EXPECT_TRUE(log.guard[3]["A"].is_null());
}

TEST(Safeguard, UsesTheValueUnderTheAnticipatedFollowerNotTheGamesValue) {
  // The game's value peaks far away (100), so alone it would accept every
  // step; the follower's value peaks at 2.3, and that is what is guarded.
  auto nash = MakeNash("{max_steps: 3, safeguard: true}", std::make_shared<Peak>(100.0));
  std::vector<PlayerNode> players{Node("A", 0, 1.0, std::make_shared<PeakAttacker>(2.3))};
  Line state({0.0});
  NoSolver solver;
  Log log;
  nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_DOUBLE_EQ(state.v[0], 2.5);
}

TEST(Safeguard, SimultaneousMovesAreShrunkTogether) {
  // Peak of the sum at 2.5; A and B push +1 each, both due every step. Step
  // 1: sum 0 → 2 (−0.5, kept). Step 2: full step to 4 (−1.5) is worse, the
  // half step to 3 (−0.5) is not: both moves halved to +0.5.
  auto nash = MakeNash("{order: simultaneous, max_steps: 2, safeguard: true}",
                       std::make_shared<Peak>(2.5));
  std::vector<PlayerNode> players{Node("A", 0, 1.0), Node("B", 1, 1.0)};
  Line state({0.0, 0.0});
  NoSolver solver;
  Log log;
  nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_DOUBLE_EQ(state.v[0], 1.5);
  EXPECT_DOUBLE_EQ(state.v[1], 1.5);
  EXPECT_EQ(log.guard[2]["A"]["outcome"], "shrunk");
  EXPECT_EQ(log.guard[2]["B"]["outcome"], "shrunk");
}

TEST(Safeguard, NeedsTheGame) {
  const ConfigError e = testing::Catch([] { MakeNash("{safeguard: true}", nullptr); });
  EXPECT_EQ(e.path(), "game.schedule.safeguard");
}

}  // namespace
}  // namespace gig
