// The MAS game's rules for every move (MasGame::MoveViolation), on case 1's
// model: distances and steps computed here from the positions, each rule
// broken on its own, and the framework's wrapper that turns a refused move
// into "stay" with a failed status.
#include <gtest/gtest.h>

#include <memory>

#include "gig/mas/mas_game.h"
#include "gig/mas/state.h"
#include "gig/move_rules.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

const Json kOperator = Json{{"max_move", 0.2}};
const std::vector<std::string> kUgvs = {"ugv.1", "ugv.2", "ugv.3", "ugv.4", "ugv.5", "ugv.6"};

Displacement Move(const std::vector<int>& robots, const Eigen::MatrixXd& deltas) {
  std::vector<std::string> ids;
  for (int r : robots) ids.push_back("r" + std::to_string(r));
  return Displacement(robots, deltas, ids);
}

Eigen::MatrixXd Row(double dx, double dy, double dz = 0.0) {
  Eigen::MatrixXd m(1, 3);
  m << dx, dy, dz;
  return m;
}

TEST(MoveRules, AMoveWithinTheRulesPasses) {
  const MasGame game(testing::MakeCase1Model());
  const MasState s(game.model().initial_positions());
  EXPECT_EQ(game.MoveViolation(s, Move({2, 3}, Eigen::MatrixXd::Constant(2, 3, 0.0)), kOperator, kUgvs), "");
  Eigen::MatrixXd d(2, 3);
  d << -0.1, -0.1, 0, 0.0, 0.2, 0;  // ugv.1 away from ugv.3, ugv.2 up: every distance grows
  EXPECT_EQ(game.MoveViolation(s, Move({2, 3}, d), kOperator, kUgvs), "");
}

TEST(MoveRules, EachRuleBrokenAloneIsNamed) {
  const MasGame game(testing::MakeCase1Model());
  const MasState s(game.model().initial_positions());
  // ugv.1 (0, 0) towards ugv.3 (1, 0) by 0.15: 0.85 apart, the minimum is 1.
  const double now = 1.0 - 0.15;
  ASSERT_LT(now, game.model().MinDistance(2, 4));
  const std::string close = game.MoveViolation(s, Move({2}, Row(0.15, 0.0)), kOperator, kUgvs);
  EXPECT_NE(close.find("ugv.1 and ugv.3 end 0.85 apart, below their minimum distance 1"), std::string::npos)
      << close;
  // Farther than max_move (0.25 > 0.2), away from everyone.
  const std::string far = game.MoveViolation(s, Move({2}, Row(-0.15, -0.2)), kOperator, kUgvs);
  EXPECT_NE(far.find("ugv.1 moves 0.25, farther than max_move 0.2"), std::string::npos) << far;
  // Without a max_move in the player's config there is no step limit.
  EXPECT_EQ(game.MoveViolation(s, Move({2}, Row(-0.15, -0.2)), Json::object(), kUgvs), "");
  // Out of the layer's plane.
  const std::string up = game.MoveViolation(s, Move({2}, Row(0.0, -0.1, 0.05)), kOperator, kUgvs);
  EXPECT_NE(up.find("ugv.1 leaves its layer's altitude"), std::string::npos) << up;
  // A robot of another player.
  const std::string other = game.MoveViolation(s, Move({0}, Row(0.0, 0.1)), kOperator, kUgvs);
  EXPECT_NE(other.find("uav.1 is not controlled by this player"), std::string::npos) << other;
  // A lost robot: the game's displacement leaves it where it is, so the rules
  // judge the move by what it does and find nothing to refuse.
  MasState lost = s;
  lost.failed().insert(3);
  EXPECT_EQ(game.MoveViolation(lost, Move({3}, Row(0.0, 0.1)), kOperator, kUgvs), "");
}

TEST(MoveRules, APairAlreadyTooCloseMayStayButNotCloseIn) {
  const MasGame game(testing::MakeCase1Model());
  Eigen::MatrixXd x = game.model().initial_positions();
  x.row(2) << 0.5, 0.0, 0.0;  // ugv.1 0.5 from ugv.3 (after an event, say)
  const MasState s(x);
  EXPECT_EQ(game.MoveViolation(s, Move({2}, Row(-0.1, 0.0)), kOperator, kUgvs), "");  // apart
  EXPECT_EQ(game.MoveViolation(s, Move({2}, Row(0.0, -0.1)), kOperator, kUgvs), "");  // a little apart
  const std::string in = game.MoveViolation(s, Move({2}, Row(0.1, 0.0)), kOperator, kUgvs);
  EXPECT_NE(in.find("ugv.1 and ugv.3 end 0.4 apart"), std::string::npos) << in;
}

// A player that returns one fixed move, for the wrapper.
class Fixed : public Player {
 public:
  explicit Fixed(std::shared_ptr<const gig::Move> move) : move_(std::move(move)) {}
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>&, Solver&) override {
    Response r;
    r.move = move_;
    r.value = 3.64;
    r.solve.status = SolveStatus::kOptimal;
    r.solve.solver_message = "fixed";
    return r;
  }

 private:
  std::shared_ptr<const gig::Move> move_;
};

struct NoSolver : Solver {
  ProgramClass Family() const override { return ProgramClass::kConic; }
};

TEST(MoveRules, TheWrapperTurnsARefusedMoveIntoStayWithAFailedStatus) {
  const MasGame game(testing::MakeCase1Model());
  const MasState s(game.model().initial_positions());
  NoSolver solver;
  auto bad = std::make_shared<Displacement>(Move({2}, Row(0.15, 0.0)));
  auto checked = WithMoveRules(std::make_shared<Fixed>(bad), game, kOperator, kUgvs);
  const Response r = checked->BestResponse(s, {}, solver);
  EXPECT_EQ(r.move, nullptr);
  EXPECT_EQ(r.solve.status, SolveStatus::kFailed);
  EXPECT_NE(r.solve.solver_message.find("move refused by the game's rules: robots ugv.1 and ugv.3"),
            std::string::npos)
      << r.solve.solver_message;
  EXPECT_TRUE(r.details.contains("refused_move"));
  auto good = std::make_shared<Displacement>(Move({2}, Row(-0.1, 0.0)));
  const Response ok = WithMoveRules(std::make_shared<Fixed>(good), game, kOperator, kUgvs)
                          ->BestResponse(s, {}, solver);
  EXPECT_EQ(ok.move, good);
  EXPECT_EQ(ok.solve.status, SolveStatus::kOptimal);
}

}  // namespace
}  // namespace gig::mas
