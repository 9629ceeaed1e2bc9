// The stackelberg plugin: with anticipation: enumerate it hands the leader
// every action of the follower's action set; with anticipation: scenarios it
// grows a working set until the follower's best reply to the leader's
// candidate is no better than the leader's value (checked against the
// enumerated optimum on a toy matrix game); nothing when there is no follower.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "gig/attacker.h"
#include "gig/concept.h"
#include "nodes.h"
#include "gig/config.h"
#include "gig/registry.h"
#include "gig/slot.h"

namespace gig {
namespace GIG_TEST_LOCAL {

struct Token : Action {
  explicit Token(int id) : id(id) {}
  Json ToJson() const override { return id; }
  int id;
};

struct Point : State {
  std::unique_ptr<State> Clone() const override { return std::make_unique<Point>(*this); }
  double DistanceTo(const State&) const override { return 0; }
};

struct ThreeActions : Attacker {
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override {
    return {std::make_shared<Token>(1), std::make_shared<Token>(2), std::make_shared<Token>(3)};
  }
  AttackResponse BestResponse(const State&) const override { return {}; }
};

struct Recorder : Player {
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>& a,
                        Solver&) override {
    seen.clear();
    for (const auto& x : a) seen.push_back(dynamic_cast<const Token&>(*x).id);
    return {};
  }
  std::vector<int> seen;
};

struct NoSolver : ConicSolver {
  SolveResult Solve(const ConvexProgram&) override { return {}; }
};

std::shared_ptr<SubgameConcept> MakeStackelberg(const std::string& params = "anticipation: enumerate") {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  Document doc = LoadDocumentString("a: {concept: stackelberg, " + params + "}", "<test>");
  SlotSection slot =
      ValidateSlot(*registry, kind::kConcept, doc.root["a"], "a", doc.source, "concept");
  return std::dynamic_pointer_cast<SubgameConcept>(
      CreateFromSlot<PluginObject>(*registry, kind::kConcept, slot, nullptr));
}

TEST(Stackelberg, LeaderAnticipatesEveryActionOfTheFollower) {
  auto concept_ = MakeStackelberg();
  ASSERT_TRUE(concept_);
  Recorder leader;
  ThreeActions follower;
  NoSolver solver;
  Response r = concept_->Respond(testing::Lead(leader, &follower), Point{}, solver);
  EXPECT_EQ(leader.seen, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(r.details["anticipated_actions"], 3);
}

TEST(Stackelberg, WithoutFollowerTheLeaderAnticipatesNothing) {
  auto concept_ = MakeStackelberg();
  Recorder leader;
  leader.seen = {99};
  NoSolver solver;
  concept_->Respond(testing::Lead(leader), Point{}, solver);
  EXPECT_TRUE(leader.seen.empty());
}

// A toy matrix game: the leader picks a row, the follower a column, the
// payoff is the leader's; the leader maximises its worst case over the
// columns it anticipates, the follower minimises the payoff of the row.
struct Row : State {
  explicit Row(int r) : row(r) {}
  std::unique_ptr<State> Clone() const override { return std::make_unique<Row>(*this); }
  double DistanceTo(const State&) const override { return 0; }
  int row;
};

struct PickRow : Move {
  explicit PickRow(int r) : row(r) {}
  void ApplyTo(State& s) const override { dynamic_cast<Row&>(s).row = row; }
  double Size() const override { return 0; }
  Json ToJson() const override { return row; }
  int row;
};

using Matrix = std::vector<std::vector<double>>;

struct RowPlayer : Player {
  explicit RowPlayer(Matrix m) : payoff(std::move(m)) {}
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>& a,
                        Solver&) override {
    ++solves;
    last_set.clear();
    for (const auto& x : a) last_set.push_back(dynamic_cast<const Token&>(*x).id);
    Response r;
    r.value = -1e300;
    int best = 0;
    for (int i = 0; i < static_cast<int>(payoff.size()); ++i) {
      double worst = 1e300;
      for (int c : last_set) worst = std::min(worst, payoff[i][c]);
      if (worst > r.value) r.value = worst, best = i;
    }
    r.move = std::make_shared<PickRow>(best);
    r.solve.status = SolveStatus::kOptimal;
    return r;
  }
  Matrix payoff;
  int solves = 0;
  std::vector<int> last_set;
};

struct ColumnPlayer : Attacker, ActionEvaluation {
  explicit ColumnPlayer(const Matrix& m) : payoff(m) {}
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override {
    std::vector<std::shared_ptr<const Action>> out;
    for (int c = 0; c < static_cast<int>(payoff[0].size()); ++c)
      out.push_back(std::make_shared<Token>(c));
    return out;
  }
  AttackResponse BestResponse(const State& s) const override {
    const int row = dynamic_cast<const Row&>(s).row;
    AttackResponse r;
    r.value = 1e300;
    for (int c = 0; c < static_cast<int>(payoff[row].size()); ++c, ++r.evaluations)
      if (payoff[row][c] < r.value) r.value = payoff[row][c], r.action = std::make_shared<Token>(c);
    return r;
  }
  double ValueAfter(const State& s, const Action& a) const override {
    return payoff[dynamic_cast<const Row&>(s).row][dynamic_cast<const Token&>(a).id];
  }
  const Matrix& payoff;
};

// The leader's robust value by brute force: max over rows of the row's minimum.
double MaxMin(const Matrix& m) {
  double best = -1e300;
  for (const auto& row : m) best = std::max(best, *std::min_element(row.begin(), row.end()));
  return best;
}

TEST(StackelbergScenarios, ReachesTheEnumeratedOptimumOnRandomMatrixGames) {
  std::srand(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int rows = 2 + trial % 5, cols = 2 + (trial * 3) % 9;
    Matrix m(rows, std::vector<double>(cols));
    for (auto& row : m)
      for (double& v : row) v = std::rand() % 1000 / 100.0;
    auto scenarios = MakeStackelberg("anticipation: scenarios");
    RowPlayer leader(m);
    ColumnPlayer follower(m);
    NoSolver solver;
    Response r = scenarios->Respond(testing::Lead(leader, &follower), Row{0}, solver);
    EXPECT_TRUE(IsUsable(r.solve.status)) << r.solve.solver_message;
    EXPECT_DOUBLE_EQ(r.value, MaxMin(m)) << "trial " << trial;
    // Each round adds a new column, so it can never take more than cols solves.
    EXPECT_LE(leader.solves, cols);
    EXPECT_EQ(r.details["scenario_rounds"], leader.solves);
  }
}

TEST(StackelbergScenarios, StartsTheNextResponseFromTheBindingActions) {
  // From row 0 the first round anticipates column 1 only, picks row 2 and
  // learns column 0; row 0 is then robust (5), bound by column 1.
  const Matrix m = {{7, 5, 5}, {9, 1, 8}, {2, 9, 9}};
  auto scenarios = MakeStackelberg("anticipation: scenarios");
  RowPlayer leader(m);
  ColumnPlayer follower(m);
  NoSolver solver;
  Response first = scenarios->Respond(testing::Lead(leader, &follower), Row{0}, solver);
  ASSERT_DOUBLE_EQ(first.value, 5);
  EXPECT_EQ(leader.solves, 2);
  // From row 2 the follower's reply now is column 0; the warm start adds the
  // binding column 1, so one solve settles it.
  leader.solves = 0;
  Response second = scenarios->Respond(testing::Lead(leader, &follower), Row{2}, solver);
  EXPECT_DOUBLE_EQ(second.value, 5);
  EXPECT_EQ(leader.solves, 1);
  EXPECT_EQ(second.details["scenario_warm_start"], 1);
  std::vector<int> set = leader.last_set;
  std::sort(set.begin(), set.end());
  EXPECT_EQ(set, (std::vector<int>{0, 1}));
}

TEST(StackelbergScenarios, TooFewRoundsIsARecordedFailureNotASilentAnswer) {
  const Matrix m = {{1, 9, 9, 9}, {9, 1, 9, 9}, {9, 9, 1, 9}, {9, 9, 9, 1}, {2, 2, 2, 2}};
  auto scenarios = MakeStackelberg("anticipation: scenarios, max_rounds: 2");
  RowPlayer leader(m);
  ColumnPlayer follower(m);
  NoSolver solver;
  Response r = scenarios->Respond(testing::Lead(leader, &follower), Row{0}, solver);
  EXPECT_EQ(r.solve.status, SolveStatus::kIterationLimit);
  EXPECT_NE(r.solve.solver_message.find("did not settle in 2 rounds"), std::string::npos)
      << r.solve.solver_message;
}

// A leader whose value overstates its own worst case a little, as an
// interior-point solver's does: the follower's reply is then "better" than
// the value yet already anticipated, and a new round would change nothing.
struct OverstatingRowPlayer : RowPlayer {
  using RowPlayer::RowPlayer;
  Response BestResponse(const State& s, const std::vector<std::shared_ptr<const Action>>& a,
                        Solver& solver) override {
    Response r = RowPlayer::BestResponse(s, a, solver);
    r.value += 1e-5;
    return r;
  }
};

TEST(StackelbergScenarios, AReplyAlreadyAnticipatedSettlesToSolverAccuracy) {
  const Matrix m = {{7, 5, 5}, {9, 1, 8}, {2, 9, 9}};
  auto scenarios = MakeStackelberg("anticipation: scenarios");
  OverstatingRowPlayer leader(m);
  ColumnPlayer follower(m);
  NoSolver solver;
  Response r = scenarios->Respond(testing::Lead(leader, &follower), Row{0}, solver);
  EXPECT_TRUE(IsUsable(r.solve.status)) << r.solve.solver_message;
  EXPECT_NEAR(r.value, 5, 1e-4);
  EXPECT_NEAR(r.details["scenario_solver_gap"].get<double>(), 1e-5, 1e-9);
}

TEST(StackelbergScenarios, AnUnsettledResponseIsAFailureAndTheLeaderStays) {
  const Matrix m = {{1, 9, 9, 9}, {9, 1, 9, 9}, {9, 9, 1, 9}, {9, 9, 9, 1}, {2, 2, 2, 2}};
  auto scenarios = MakeStackelberg("anticipation: scenarios, max_rounds: 2");
  RowPlayer leader(m);
  ColumnPlayer follower(m);
  NoSolver solver;
  Response r = scenarios->Respond(testing::Lead(leader, &follower), Row{0}, solver);
  EXPECT_FALSE(IsUsable(r.solve.status));
  EXPECT_EQ(r.move, nullptr);  // PickRow cannot scale: no move at all
}

}  // namespace
}  // namespace gig
