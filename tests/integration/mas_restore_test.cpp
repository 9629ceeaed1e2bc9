// The operator's recovery policy, on the paper's case 1 composed from its
// file with the real plugins: when two UGVs are closer than ρ (as after a
// spoofing attack; a document cannot start that way), the UGV operator with
// recovery: restore responds with the exact restoration move (Ipopt), after
// which every pair involving a UGV keeps its exact minimum distance; with
// the default (relax) it solves its SDP as usual.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "gig/engine.h"
#include "gig/mas/state.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

struct Crowded {
  Composition composition;
  std::unique_ptr<mas::MasState> state;
};

Crowded CrowdedCase1(const std::string& recovery, double max_move = 0.2) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.players[1].recovery=" + recovery);
  ApplyOverride(doc, "game.players[1].max_move=" + std::to_string(max_move));
  Crowded c{Compose(BuiltRegistry(), doc), nullptr};
  Eigen::MatrixXd x = mas::AsMas(*c.composition.game->InitialState()).positions();
  x.row(3) << 0.0, 0.7, 0.0;  // ugv.2 (robot 3) 0.7 from ugv.1 at the origin; ρ = 1
  c.state = std::make_unique<mas::MasState>(x);
  return c;
}

TEST(MasRestore, RestoreMoveRecoversEveryExactMinimumDistance) {
  Crowded c = CrowdedCase1("restore");
  PlayerNode& p2 = c.composition.players[1];
  const Response r = p2.player->BestResponse(*c.state, {}, *c.composition.solver);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
  EXPECT_EQ(r.details["recovery"], "restore");
  EXPECT_NEAR(r.details["shortfall"].get<double>(), 0.3, 1e-12);
  EXPECT_LE(r.move->Size(), 0.2 + 1e-9);
  r.move->ApplyTo(*c.state);
  // Robots: uav.1, uav.2 (altitude 1.2), ugv.1..6; ρ = 1 within a layer, 1.2 across.
  const Eigen::MatrixXd& x = c.state->positions();
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) {
      if (i < 2 && j < 2) continue;  // the UAV pair is not P2's
      const double rho = (i < 2) != (j < 2) ? 1.2 : 1.0;
      EXPECT_GE((x.row(i) - x.row(j)).norm(), rho) << i << "," << j;
    }
  // Restored, the operator is back to its SDP.
  const Response next = p2.player->BestResponse(*c.state, {}, *c.composition.solver);
  EXPECT_FALSE(next.details.contains("recovery"));
}

// 0.3 short, and the two UGVs may close it by 2 × 0.05 at most.
TEST(MasRestore, UnreachableRestorationIsRecordedInfeasibleAndTheRobotsStay) {
  Crowded c = CrowdedCase1("restore", 0.05);
  const Response r =
      c.composition.players[1].player->BestResponse(*c.state, {}, *c.composition.solver);
  EXPECT_EQ(r.solve.status, SolveStatus::kInfeasible) << r.solve.solver_message;
  EXPECT_NE(r.solve.solver_message.find("Infeasible"), std::string::npos);
  EXPECT_EQ(r.details["recovery"], "restore");
  EXPECT_EQ(r.move->Size(), 0.0);
}

TEST(MasRestore, DefaultRecoveryDoesNotRestore) {
  Crowded c = CrowdedCase1("relax");
  const Response r =
      c.composition.players[1].player->BestResponse(*c.state, {}, *c.composition.solver);
  EXPECT_FALSE(r.details.contains("recovery"));
}

TEST(MasRestore, RestoreSolverIsValidatedWithPathWhenUsed) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.players[1].recovery=restore");
  ApplyOverride(doc, "game.players[1].restore_solver={plugin: ipopt, tol: -1}");
  try {
    Compose(BuiltRegistry(), doc);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "game.players[1].restore_solver.tol");
  }
}

}  // namespace
}  // namespace gig::testing
