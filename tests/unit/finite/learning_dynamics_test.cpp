// Best-response dynamics and fictitious play on games whose behaviour is
// known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gig/finite/game_generators.h"
#include "gig/finite/learning_dynamics.h"
#include "gig/finite/textbook_games.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

// (H,H): the row player (who wants to match) stays; the column player
// switches to T, the row to T, the column to H, the row to H, and the state
// (H,H), column to move, repeats: a cycle of four moves through all four
// profiles, never an equilibrium.
TEST(FiniteLearningTest, BestResponseDynamicsCyclesOnMatchingPennies) {
  const NormalFormGame g = MatchingPennies();
  const BestResponseTrajectory t = BestResponseDynamics(g.RowPayoffs(), g.ColumnPayoffs(), 0, 0, 1000);
  EXPECT_EQ(t.outcome, DynamicsOutcome::kCycled) << ToString(t.outcome);
  EXPECT_EQ(t.cycle_length, 4);
  const std::vector<std::pair<int, int>> expected{{0, 0}, {0, 1}, {1, 1}, {1, 0}, {0, 0}};
  EXPECT_EQ(t.profiles, expected);
}

TEST(FiniteLearningTest, BestResponseDynamicsReachesDefectDefect) {
  const NormalFormGame g = PrisonersDilemma();
  const BestResponseTrajectory t = BestResponseDynamics(g.RowPayoffs(), g.ColumnPayoffs(), 0, 0, 1000);
  EXPECT_EQ(t.outcome, DynamicsOutcome::kConverged);
  EXPECT_EQ(t.profiles.back(), std::make_pair(1, 1));
}

// In a pure coordination game the column player's first move coordinates.
TEST(FiniteLearningTest, BestResponseDynamicsCoordinates) {
  const NormalFormGame g = RandomCoordinationGame(2, 5, 1, 9, 3);
  const BestResponseTrajectory t = BestResponseDynamics(g.RowPayoffs(), g.ColumnPayoffs(), 2, 4, 1000);
  EXPECT_EQ(t.outcome, DynamicsOutcome::kConverged);
  EXPECT_EQ(t.profiles.back().first, t.profiles.back().second);
}

// Prisoner's dilemma from (C, C): afterwards both always defect, so after t
// rounds each plays C with frequency 1/t. Against y = (1/t, 1 − 1/t), D is
// worth 5/t + (1 − 1/t) and C 3/t, a difference (t + 1)/t, and the gain
// from deviating is that times 1/t: NashConv = 2(t + 1)/t² exactly.
TEST(FiniteLearningTest, FictitiousPlayNashConvOnPrisonersDilemmaIsExact) {
  const NormalFormGame g = PrisonersDilemma();
  const FictitiousPlayResult r = FictitiousPlay(g.RowPayoffs(), g.ColumnPayoffs(), 0, 0, 4096, 0.0);
  EXPECT_EQ(r.outcome, DynamicsOutcome::kStepLimit);
  ASSERT_EQ(r.history.size(), 13u);  // rounds 1, 2, 4, ..., 4096
  for (const FictitiousPlayPoint& p : r.history) {
    const double t = p.round;
    EXPECT_NEAR(p.nash_conv, 2 * (t + 1) / (t * t), 1e-12) << "round " << p.round;
  }
  // With a tolerance it stops at the first round where 2(t+1)/t² ≤ 0.01: t = 201.
  const FictitiousPlayResult s = FictitiousPlay(g.RowPayoffs(), g.ColumnPayoffs(), 0, 0, 4096, 0.01);
  EXPECT_EQ(s.outcome, DynamicsOutcome::kConverged);
  EXPECT_EQ(s.history.back().round, 201);
}

// Matching pennies: the empirical frequencies approach (½, ½) (Robinson
// 1951), but slowly: the NashConv of the empirical profile falls like
// t^(−1/2) (halving per 4× rounds; 0.0055 after 65536), not geometrically.
// The numbers are printed; docs/finite.md quotes them.
TEST(FiniteLearningTest, FictitiousPlayOnMatchingPenniesConvergesSlowly) {
  const NormalFormGame g = MatchingPennies();
  const FictitiousPlayResult r =
      FictitiousPlay(g.RowPayoffs(), g.ColumnPayoffs(), 0, 0, 1 << 16, 1e-6);
  for (const FictitiousPlayPoint& p : r.history)
    std::printf("fictitious play, matching pennies: round %6d NashConv %.3g\n", p.round, p.nash_conv);
  EXPECT_EQ(r.outcome, DynamicsOutcome::kStepLimit);  // not within 1e-6 in 65536 rounds
  EXPECT_NEAR(r.row_frequencies[0], 0.5, 0.02);
  EXPECT_NEAR(r.column_frequencies[0], 0.5, 0.02);
  EXPECT_LT(r.history.back().nash_conv, 0.05);
  EXPECT_LT(r.history.back().nash_conv, r.history[4].nash_conv);  // lower than at round 16
  // Slow: still above 1/t (a geometric or 1/t rate would be far below).
  EXPECT_GT(r.history.back().nash_conv, 100.0 / (1 << 16));
}

}  // namespace
}  // namespace gig::finite
