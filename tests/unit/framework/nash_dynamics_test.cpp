// The nash plugin's best-response dynamics on a toy game whose every step can
// be worked out by hand: coordinates on a line, each player moving its own
// coordinate towards a target by at most `step`.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "gig/concept.h"
#include "gig/config.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "line_game.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing::Line;
using testing::Shift;

// Moves coordinate `mine` towards `target` (a fixed value, or another
// coordinate when `follow` ≥ 0) by at most `step`.
class Chaser : public Player {
 public:
  Chaser(int mine, double target, int follow, double step)
      : mine_(mine), target_(target), follow_(follow), step_(step) {}
  Response BestResponse(const State& state, const std::vector<std::shared_ptr<const Action>>&,
                        Solver&) override {
    ++calls;
    const auto& v = dynamic_cast<const Line&>(state).v;
    const double goal = follow_ >= 0 ? v[follow_] : target_;
    Response r;
    r.move = std::make_shared<Shift>(mine_, std::clamp(goal - v[mine_], -step_, step_));
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
  int calls = 0;

 private:
  int mine_;
  double target_;
  int follow_;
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
    for (const auto& m : moves) {
      if (m.skipped) {
        skipped[step].push_back(m.player);
      } else {
        moved[step].push_back(m.player);
        deltas[step][m.player] = dynamic_cast<const Shift&>(*m.response.move).delta();
      }
    }
  }
  std::map<int, std::vector<double>> values;
  std::map<int, std::vector<std::string>> moved, skipped;
  std::map<int, std::map<std::string, double>> deltas;
};

std::shared_ptr<DynamicsConcept> MakeNash(const std::string& schedule) {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  Document doc = LoadDocumentString("game: {concept: nash, schedule: " + schedule + "}", "<test>");
  SlotSection slot = ValidateSlot(*registry, kind::kConcept, doc.root["game"], "game", doc.source,
                                  "concept");
  return std::dynamic_pointer_cast<DynamicsConcept>(
      CreateFromSlot<PluginObject>(*registry, kind::kConcept, slot, nullptr));
}

PlayerNode Node(const std::string& name, int period, std::shared_ptr<Chaser> p) {
  PlayerNode node = ComposePlayer(name, period, std::move(p));
  node.subgame = std::make_shared<Alone>();
  return node;
}

TEST(NashDynamics, PlayersUpdateOnlyAtMultiplesOfTheirPeriods) {
  auto nash = MakeNash("{max_steps: 12, tolerance: 0}");
  std::vector<PlayerNode> players{Node("A", 2, std::make_shared<Chaser>(0, 100.0, -1, 1.0)),
                                  Node("B", 3, std::make_shared<Chaser>(1, -100.0, -1, 1.0))};
  Line state({0.0, 0.0});
  NoSolver solver;
  Log log;
  RunOutcome out = nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_EQ(out.steps, 12);
  EXPECT_FALSE(out.converged);
  for (int k = 1; k <= 12; ++k) {
    std::vector<std::string> expected;
    if (k % 2 == 0) expected.push_back("A");
    if (k % 3 == 0) expected.push_back("B");
    EXPECT_EQ(log.moved[k], expected) << "step " << k;
  }
  EXPECT_DOUBLE_EQ(state.v[0], 6.0);   // 6 updates of +1
  EXPECT_DOUBLE_EQ(state.v[1], -4.0);  // 4 updates of −1
}

TEST(NashDynamics, SequentialOrderShowsEachPlayerThePreviousMove) {
  // B follows A's coordinate. At step 2 both are due: A moves 0 → 1 first,
  // then B sees 1 and moves 0 → 0.5 (step limit 0.5).
  auto nash = MakeNash("{order: sequential, max_steps: 2}");
  std::vector<PlayerNode> players{Node("A", 2, std::make_shared<Chaser>(0, 5.0, -1, 1.0)),
                                  Node("B", 2, std::make_shared<Chaser>(1, 0.0, 0, 0.5))};
  Line state({0.0, 0.0});
  NoSolver solver;
  Log log;
  nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_DOUBLE_EQ(log.deltas[2]["A"], 1.0);
  EXPECT_DOUBLE_EQ(log.deltas[2]["B"], 0.5);
}

TEST(NashDynamics, SimultaneousOrderShowsEveryPlayerTheSameState) {
  // Same game, simultaneous: B sees A's coordinate still at 0 and stays.
  auto nash = MakeNash("{order: simultaneous, max_steps: 2}");
  std::vector<PlayerNode> players{Node("A", 2, std::make_shared<Chaser>(0, 5.0, -1, 1.0)),
                                  Node("B", 2, std::make_shared<Chaser>(1, 0.0, 0, 0.5))};
  Line state({0.0, 0.0});
  NoSolver solver;
  Log log;
  nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_DOUBLE_EQ(log.deltas[2]["A"], 1.0);
  EXPECT_DOUBLE_EQ(log.deltas[2]["B"], 0.0);
  EXPECT_DOUBLE_EQ(state.v[0], 1.0);
  EXPECT_DOUBLE_EQ(state.v[1], 0.0);
}

TEST(NashDynamics, StopsAtTheFixedPointAndSkipsPlayersWhoseViewDidNotChange) {
  // A walks from 0 to 2 in steps of 1 (moves at steps 1, 2; at step 3 it moves
  // 0). B (period 2) follows A. Then nothing moves: the run stops at the first
  // step k > max period where no coordinate changed over any player's period.
  auto nash = MakeNash("{max_steps: 50, tolerance: 1.0e-9}");
  auto a = std::make_shared<Chaser>(0, 2.0, -1, 1.0);
  auto b = std::make_shared<Chaser>(1, 0.0, 0, 10.0);
  std::vector<PlayerNode> players{Node("A", 1, a), Node("B", 2, b)};
  Line state({0.0, 0.0});
  NoSolver solver;
  Log log;
  RunOutcome out = nash->Run(players, state, solver, EventSchedule{}, log);
  EXPECT_TRUE(out.converged);
  EXPECT_DOUBLE_EQ(state.v[0], 2.0);
  EXPECT_DOUBLE_EQ(state.v[1], 2.0);
  // Step 1: A 0→1. Step 2: A 1→2, B 0→2. Step 3: A moves 0. Step 4: A
  // skipped (its last move was 0, nothing changed), B moves 0; now
  // x(4) = x(3) (A's period 1) and x(4) = x(2) (B's period 2) → stop.
  EXPECT_EQ(out.steps, 4);
  EXPECT_EQ(log.moved[3], std::vector<std::string>{"A"});
  EXPECT_EQ(log.skipped[4], std::vector<std::string>{"A"});
  EXPECT_EQ(log.moved[4], std::vector<std::string>{"B"});
  EXPECT_EQ(a->calls, 3);
  EXPECT_EQ(b->calls, 2);
}

}  // namespace
}  // namespace gig
