// The strong Stackelberg commitment by the multiple-LPs method, each LP
// solved by CSDP and by SDPA through gig::Solver, against: the classic
// commitment example solved by hand, and an independent brute force over
// the vertices of each follower reply's region {x ∈ simplex : j is a best
// reply to x} (a linear objective is maximised at a vertex).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gig/error.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/polytope_vertices.h"
#include "gig/finite/security_game.h"
#include "gig/finite/seeded_random.h"
#include "gig/finite/stackelberg_commitment.h"
#include "commitment_brute_force.h"
#include "sdp_solvers.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

using testing::BruteForceCommitmentValue;
using testing_solvers::MakeSdpSolver;
using testing_solvers::SdpSolverNames;
using testing_solvers::SolverName;


class FiniteStackelbergTest : public ::testing::TestWithParam<std::string> {};

// Conitzer & Sandholm (EC 2006, §1) and von Stengel & Zamir ("Leadership
// games with convex strategy sets", GEB 69, 2010, Fig. 1): leader A =
// [[2, 4], [1, 3]], follower B = [[1, 0], [0, 1]]. Row 0 strictly dominates
// for the leader, so the only Nash equilibrium is (row 0, column 0), value 2.
// Committing to x = (p, 1 − p): the follower's column 1 is a best reply iff
// 1 − p ≥ p, i.e. p ≤ ½, giving the leader 4p + 3(1 − p) = 3 + p, at most 3.5
// at p = ½; column 0 (p ≥ ½) gives 2p + (1 − p) = 1 + p ≤ 2. So the strong
// Stackelberg value is 3.5 at x = (½, ½), follower column 1 (tie broken for
// the leader), against 2 in the Nash equilibrium.
TEST_P(FiniteStackelbergTest, ClassicCommitmentExampleBeatsNash) {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 2, 4, 1, 3;
  b << 1, 0, 0, 1;
  auto solver = MakeSdpSolver(GetParam());
  const StackelbergCommitment c = StrongStackelberg(a, b, *solver);
  EXPECT_NEAR(c.leader_value, 3.5, 1e-7);
  EXPECT_EQ(c.follower_reply, 1);
  EXPECT_NEAR(c.leader_strategy[0], 0.5, 1e-7);
  EXPECT_NEAR(c.follower_value, 0.5, 1e-7);
  ASSERT_EQ(c.lps.size(), 2u);
  for (const FollowerReplyLp& lp : c.lps) EXPECT_TRUE(IsUsable(lp.status)) << ToString(lp.status);
  EXPECT_NEAR(c.lps[0].leader_value, 2.0, 1e-7);

  const std::vector<BimatrixEquilibrium> nash = EnumerateExtremeEquilibria(a, b);
  ASSERT_EQ(nash.size(), 1u);
  EXPECT_DOUBLE_EQ(nash[0].row_payoff, 2.0);
  EXPECT_NEAR(BruteForceCommitmentValue(a, b), 3.5, 1e-12);
}

// A follower reply that is strictly dominated is never a best reply: its LP
// is infeasible, reported as such, and the commitment uses the others.
TEST_P(FiniteStackelbergTest, DominatedReplyLpIsReportedInfeasible) {
  Eigen::MatrixXd a(2, 3), b(2, 3);
  a << 1, 5, 9, 2, 0, 9;
  b << 3, 1, 0, 1, 3, 0;  // column 2 is strictly dominated for the follower
  auto solver = MakeSdpSolver(GetParam());
  const StackelbergCommitment c = StrongStackelberg(a, b, *solver);
  ASSERT_EQ(c.lps.size(), 3u);
  EXPECT_EQ(c.lps[2].status, SolveStatus::kInfeasible);
  EXPECT_NE(c.follower_reply, 2);
  EXPECT_NEAR(c.leader_value, BruteForceCommitmentValue(a, b), 1e-7);
}

// A solver that fails: the failure is an error naming the reply and status.
class FailingSolver : public ConicSolver {
 public:
  SolveResult Solve(const ConvexProgram&) override {
    SolveResult r;
    r.status = SolveStatus::kIterationLimit;
    r.solver_code = 4;
    r.solver_message = "maximum iterations reached";
    return r;
  }
};

TEST(FiniteStackelbergStatusTest, UnusableStatusIsAnErrorNamingIt) {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 2, 4, 1, 3;
  b << 1, 0, 0, 1;
  FailingSolver solver;
  try {
    StrongStackelberg(a, b, solver);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("follower reply 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(ToString(SolveStatus::kIterationLimit)),
              std::string::npos) << e.what();
  }
}

// The same solver through SolveCommitmentLps: nothing thrown, every LP's
// status, code and message recorded, no commitment (follower_reply −1).
TEST(FiniteStackelbergStatusTest, SolveCommitmentLpsRecordsEveryStatusWithoutThrowing) {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 2, 4, 1, 3;
  b << 1, 0, 0, 1;
  FailingSolver solver;
  StackelbergCommitment c;
  ASSERT_NO_THROW(c = SolveCommitmentLps(a, b, solver));
  EXPECT_EQ(c.follower_reply, -1);
  ASSERT_EQ(c.lps.size(), 2u);
  for (const FollowerReplyLp& lp : c.lps) {
    EXPECT_EQ(lp.status, SolveStatus::kIterationLimit);
    EXPECT_EQ(lp.solver_code, 4);
    EXPECT_EQ(lp.solver_message, "maximum iterations reached");
  }
}

// Random games, integer payoffs from small ranges (ties, lower-dimensional
// best-reply regions) and a wide range: LP method = brute force to 1e-7, and
// the reported strategy makes the reported reply a best reply.
TEST_P(FiniteStackelbergTest, MultipleLpsEqualBruteForceOnRandomGames) {
  auto solver = MakeSdpSolver(GetParam());
  int games = 0, lps = 0, infeasible = 0, polished = 0;
  double max_difference = 0;
  std::uint64_t seed = 100;
  for (auto [m, n] : std::vector<std::pair<int, int>>{{2, 2}, {2, 3}, {3, 2}, {3, 3}, {4, 3},
                                                      {3, 5}, {5, 5}, {6, 4}})
    for (auto [lo, hi] : std::vector<std::pair<int, int>>{{0, 2}, {-3, 3}, {-100, 100}}) {
      const NormalFormGame game = RandomIntegerGame({m, n}, lo, hi, ++seed);
      const Eigen::MatrixXd a = game.RowPayoffs(), b = game.ColumnPayoffs();
      SCOPED_TRACE(std::to_string(m) + "×" + std::to_string(n) + " seed " + std::to_string(seed));
      const StackelbergCommitment c = StrongStackelberg(a, b, *solver);
      const double truth = BruteForceCommitmentValue(a, b);
      EXPECT_NEAR(c.leader_value, truth, 1e-7);
      max_difference = std::max(max_difference, std::abs(c.leader_value - truth));
      const Eigen::RowVectorXd follower = c.leader_strategy.transpose() * b;
      EXPECT_GE(follower[c.follower_reply], follower.maxCoeff() - 1e-6 * std::max(1.0, b.cwiseAbs().maxCoeff()));
      ++games;
      for (const FollowerReplyLp& lp : c.lps) {
        ++lps;
        infeasible += lp.status == SolveStatus::kInfeasible;
        polished += lp.polished;
      }
    }
  EXPECT_EQ(games, 24);
  std::printf("commitment vs brute force (%s): %d games, %d LPs, %d infeasible, %d polished, "
              "max difference %.3g\n",
              GetParam().c_str(), games, lps, infeasible, polished, max_difference);
}

// Two targets, one resource, coverage c on target 0 and 1 − c on target 1:
//   target 0: defender +1 covered / −2 uncovered, attacker −1 / +2;
//   target 1: defender +1 / −1, attacker −1 / +1.
// Ua(0) = 2 − 3c, Ua(1) = 2c − 1: target 0 is a best reply iff c ≤ 3/5, where
// Ud(0) = 3c − 2 peaks at −1/5; target 1 iff c ≥ 3/5, where Ud(1) = 1 − 2c
// peaks at −1/5 too. So the defender's value is −1/5 at c = (3/5, 2/5) and
// the attacker gets 1/5 (either target). Both solutions must say so.
TEST_P(FiniteStackelbergTest, TwoTargetSecurityGameMatchesHandSolution) {
  SecurityGame game;
  game.resources = 1;
  game.targets = {{1, -2, -1, 2}, {1, -1, -1, 1}};
  auto solver = MakeSdpSolver(GetParam());
  const SecurityCommitment compact = SolveSecurityGameCompact(game, *solver);
  EXPECT_NEAR(compact.defender_value, -0.2, 1e-7);
  EXPECT_NEAR(compact.attacker_value, 0.2, 1e-7);
  EXPECT_NEAR(compact.coverage[0], 0.6, 1e-7);
  EXPECT_NEAR(compact.coverage[1], 0.4, 1e-7);

  const NormalFormGame normal = SecurityNormalForm(game);
  ASSERT_EQ(normal.num_actions(0), 2);  // {0}, {1}
  const StackelbergCommitment c = StrongStackelberg(normal.RowPayoffs(), normal.ColumnPayoffs(), *solver);
  EXPECT_NEAR(c.leader_value, -0.2, 1e-7);
  EXPECT_NEAR(c.leader_strategy[0], 0.6, 1e-7);  // the allocation {0} is coverage of target 0
}

// Random security games (defender gains from coverage, attacker loses):
// the compact coverage LPs, the normal form's multiple LPs and the brute
// force on the normal form agree.
TEST_P(FiniteStackelbergTest, SecurityCompactLpEqualsNormalForm) {
  auto solver = MakeSdpSolver(GetParam());
  SeededEngine engine(7);
  for (auto [targets, resources] : std::vector<std::pair<int, int>>{{2, 1}, {3, 1}, {3, 2}, {4, 2},
                                                                     {5, 2}, {5, 3}, {6, 1}}) {
    SecurityGame game;
    game.resources = resources;
    for (int t = 0; t < targets; ++t) {
      SecurityTarget s;
      s.defender_uncovered = static_cast<double>(UniformInt(engine, -10, 0));
      s.defender_covered = s.defender_uncovered + static_cast<double>(UniformInt(engine, 1, 10));
      s.attacker_covered = static_cast<double>(UniformInt(engine, -10, 0));
      s.attacker_uncovered = s.attacker_covered + static_cast<double>(UniformInt(engine, 1, 10));
      game.targets.push_back(s);
    }
    SCOPED_TRACE(std::to_string(targets) + " targets, " + std::to_string(resources) + " resources");
    const SecurityCommitment compact = SolveSecurityGameCompact(game, *solver);
    const NormalFormGame normal = SecurityNormalForm(game);
    const Eigen::MatrixXd a = normal.RowPayoffs(), b = normal.ColumnPayoffs();
    const StackelbergCommitment c = StrongStackelberg(a, b, *solver);
    EXPECT_NEAR(compact.defender_value, c.leader_value, 1e-7);
    EXPECT_NEAR(c.leader_value, BruteForceCommitmentValue(a, b), 1e-7);
    EXPECT_NEAR(compact.coverage.sum(), resources, 1e-9);
  }
}

TEST(FiniteSecurityGameTest, AllocationsAreEveryResourceSetOnce) {
  SecurityGame game;
  game.targets.resize(5);
  game.resources = 2;
  const std::vector<std::vector<int>> sets = DefenderAllocations(game);
  ASSERT_EQ(sets.size(), 10u);  // C(5, 2)
  EXPECT_EQ(sets.front(), (std::vector<int>{0, 1}));
  EXPECT_EQ(sets.back(), (std::vector<int>{3, 4}));
  game.resources = 6;
  EXPECT_THROW(DefenderAllocations(game), Error);
  game.resources = 1;
  game.targets[2].attacker_covered = std::nan("");
  EXPECT_THROW(SecurityNormalForm(game), Error);
}

INSTANTIATE_TEST_SUITE_P(Solvers, FiniteStackelbergTest, ::testing::ValuesIn(SdpSolverNames()),
                         SolverName());

}  // namespace
}  // namespace gig::finite
