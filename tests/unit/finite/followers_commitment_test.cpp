// A leader over two followers who play the bimatrix game its commitment
// induces (gig/finite/pure_equilibria.h, gig/finite/followers_commitment.h),
// on random integer games with payoffs in [0, 3] (ties are common), against
// the loops of followers_brute_force.h: the followers' selected pure
// equilibrium at pure and mixed commitments; the multiple LPs' commitment
// (csdp and sdpa) against the breakpoints of x = (t, 1 − t) for two leader
// actions, and for three against the best vertex of every profile's region
// and a grid over the simplex that no LP optimum may be beaten by; each
// LP's x checked to make its profile an equilibrium with the value claimed.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "followers_brute_force.h"
#include "gig/finite/followers_commitment.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/pure_equilibria.h"
#include "gig/finite/seeded_random.h"
#include "sdp_solvers.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

using testing::ThreeTables;
using testing_solvers::MakeSdpSolver;
using testing_solvers::SdpSolverNames;

const std::vector<int> kFollowers{1, 2};

NormalFormGame RandomThreePlayerGame(int m, int n1, int n2, std::uint64_t seed) {
  return RandomIntegerGame({m, n1, n2}, 0, 3, seed);
}

// A random point of the m-simplex (or a vertex, or the centre).
Eigen::VectorXd SomeCommitment(int m, int which, std::uint64_t seed) {
  if (which < m) return Eigen::VectorXd::Unit(m, which);
  if (which == m) return Eigen::VectorXd::Constant(m, 1.0 / m);
  std::mt19937_64 rng(seed);
  Eigen::VectorXd x(m);
  for (int i = 0; i < m; ++i) x[i] = std::uniform_int_distribution<int>(0, 4)(rng);
  if (x.sum() == 0) x[0] = 1;
  return x / x.sum();
}

MixedProfile WithLeader(const NormalFormGame& g, const Eigen::VectorXd& x) {
  MixedProfile p = UniformProfile(g);
  p[0] = x;
  return p;
}

TEST(FollowersEquilibria, SelectedPureEquilibriumIsTheBruteForceOne) {
  int multiple = 0, none = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const int m = 2 + static_cast<int>(seed % 2), n1 = 2 + static_cast<int>(seed % 3 == 0),
              n2 = 2 + static_cast<int>(seed % 4 == 0);
    const NormalFormGame game = RandomThreePlayerGame(m, n1, n2, seed);
    const ThreeTables truth(game);
    for (int which = 0; which < m + 4; ++which) {
      const Eigen::VectorXd x = SomeCommitment(m, which, seed * 100 + which);
      for (bool optimistic : {true, false}) {
        const auto want = testing::Select(truth, x, optimistic);
        const auto got = SelectPureEquilibrium(
            game, WithLeader(game, x), kFollowers, 0,
            optimistic ? EquilibriumRule::kOptimistic : EquilibriumRule::kPessimistic);
        ASSERT_EQ(got.has_value(), want.has_value()) << "seed " << seed << " x " << x.transpose();
        ++checked;
        if (!want) {
          ++none;
          continue;
        }
        EXPECT_EQ(got->actions, (std::vector<int>{want->j, want->k})) << "seed " << seed;
        EXPECT_NEAR(got->favoured_value, want->value, 1e-12);
        EXPECT_EQ(got->equilibria, static_cast<std::size_t>(want->equilibria));
        multiple += want->equilibria > 1 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(multiple, 20) << "the games should have several equilibria to select among";
  EXPECT_GT(none, 5) << "some commitments should leave no pure equilibrium";
}

// The LP commitment's own checks: its profile is an equilibrium at its x
// (the test's check), and the value it claims is the leader's payoff there.
void ExpectVerified(const ThreeTables& truth, const FollowersCommitment& c, const std::string& what) {
  ASSERT_EQ(c.followers_profile.size(), 2u) << what;
  const Eigen::VectorXd& x = c.leader_strategy;
  EXPECT_NEAR(x.sum(), 1.0, 1e-12) << what;
  EXPECT_GE(x.minCoeff(), 0.0) << what;
  EXPECT_TRUE(truth.IsEquilibrium(x, c.followers_profile[0], c.followers_profile[1])) << what;
  EXPECT_NEAR(truth.U(0, x, c.followers_profile[0], c.followers_profile[1]), c.leader_value, 1e-12)
      << what;
}

// Games are drawn until 20 of them have a mixed commitment better than
// every pure one (about one in nine with payoffs in [0, 3]); every game
// drawn is compared.
TEST(FollowersCommitment, TwoLeaderActionsEqualTheBestBreakpoint) {
  std::vector<std::unique_ptr<ConicSolver>> solvers;
  for (const std::string& name : SdpSolverNames()) solvers.push_back(MakeSdpSolver(name));
  int beats_pure = 0, ties = 0, games = 0;
  for (std::uint64_t seed = 1; seed <= 1000 && beats_pure < 20; ++seed, ++games) {
    const NormalFormGame game = RandomThreePlayerGame(2, 2 + (seed % 2), 2 + (seed % 3 == 0), seed);
    const ThreeTables truth(game);
    const auto [want, at] = testing::BestMixedByBreakpoints(truth);
    for (std::size_t s = 0; s < solvers.size(); ++s) {
      const FollowersCommitment c =
          SolveFollowersCommitmentLps(game, UniformProfile(game), {0, kFollowers}, *solvers[s]);
      const std::string what = SdpSolverNames()[s] + " seed " + std::to_string(seed);
      if (!std::isfinite(want)) {  // no commitment leaves the followers a pure equilibrium
        EXPECT_TRUE(c.followers_profile.empty()) << what;
        continue;
      }
      ExpectVerified(truth, c, what);
      EXPECT_NEAR(c.leader_value, want, 1e-7 * truth.range[0]) << what << " (truth at t = " << at << ")";
      // Ties between LPs: the first profile among the best (the stated rule).
      for (const FollowersProfileLp& e : c.lps)
        if (e.equilibrium && e.lp.leader_value > want - 1e-7 * truth.range[0]) {
          EXPECT_EQ(e.profile, c.followers_profile) << what;
          break;
        }
    }
    if (!std::isfinite(want)) continue;
    const testing::PureTruth pure = testing::BestPureCommitment(truth, true);
    if (pure.action < 0 || want > pure.pick.value + 1e-6) ++beats_pure;
    Eigen::VectorXd x(2);
    x << at, 1 - at;
    if (testing::Select(truth, x, true)->equilibria > 1) ++ties;
  }
  RecordProperty("games", games);
  RecordProperty("ties", ties);
  EXPECT_EQ(beats_pure, 20) << "in " << games << " games";
  EXPECT_GT(ties, 20) << "the best commitments should leave followers several equilibria";
}

// As above: until 20 games have a mixed commitment better than every pure one.
TEST(FollowersCommitment, ThreeLeaderActionsEqualTheBestVertexAndNoGridPointBeatsThem) {
  auto solver = MakeSdpSolver("csdp");
  int beats_pure = 0, games = 0;
  for (std::uint64_t seed = 101; seed <= 2000 && beats_pure < 20; ++seed, ++games) {
    const NormalFormGame game = RandomThreePlayerGame(3, 2 + (seed % 2), 2, seed);
    const ThreeTables truth(game);
    const FollowersCommitment c =
        SolveFollowersCommitmentLps(game, UniformProfile(game), {0, kFollowers}, *solver);
    const std::string what = "seed " + std::to_string(seed);
    const double vertex = testing::BestMixedByVertices(truth);
    if (!std::isfinite(vertex)) {
      EXPECT_TRUE(c.followers_profile.empty()) << what;
      continue;
    }
    ExpectVerified(truth, c, what);
    EXPECT_NEAR(c.leader_value, vertex, 1e-7 * truth.range[0]) << what;
    EXPECT_LE(testing::BestOnGrid(truth, 24), c.leader_value + 1e-9 * truth.range[0]) << what;
    const testing::PureTruth pure = testing::BestPureCommitment(truth, true);
    if (pure.action < 0 || vertex > pure.pick.value + 1e-6) ++beats_pure;
  }
  RecordProperty("games", games);
  EXPECT_EQ(beats_pure, 20) << "in " << games << " games";
}

// The example of examples/games_in_games/finite_commitment.yaml by hand
// (its comment): (f0, g0) for t ≤ 1/3, (f1, g0) only at t = 1/2, (f1, g1)
// for t ≥ 1/2, none between 1/3 and 1/2; the best commitment is (½, ½)
// with (f1, g0) and 2.
TEST(FollowersCommitment, TheExampleGameByHand) {
  std::vector<std::vector<double>> t(3, std::vector<double>(8));
  const double l[8] = {1, 0, 3, 1, 0, 1, 1, 2}, f1[8] = {2, 2, 3, 3, 2, 1, 1, 2},
               f2[8] = {0, 2, 1, 2, 1, 0, 3, 2};
  for (int k = 0; k < 8; ++k) {
    t[0][k] = l[k];
    t[1][k] = f1[k];
    t[2][k] = f2[k];
  }
  const NormalFormGame game({2, 2, 2}, t);
  const auto at = [&](double p) {
    Eigen::VectorXd x(2);
    x << p, 1 - p;
    return SelectPureEquilibrium(game, WithLeader(game, x), kFollowers, 0, EquilibriumRule::kOptimistic);
  };
  EXPECT_EQ(at(0.2)->actions, (std::vector<int>{0, 0}));
  EXPECT_FALSE(at(0.4).has_value());
  EXPECT_EQ(at(0.5)->actions, (std::vector<int>{1, 0}));
  EXPECT_EQ(at(0.5)->equilibria, 2u);
  EXPECT_DOUBLE_EQ(at(0.5)->favoured_value, 2.0);
  EXPECT_EQ(at(0.8)->actions, (std::vector<int>{1, 1}));
  for (const std::string& solver_name : SdpSolverNames()) {
    auto solver = MakeSdpSolver(solver_name);
    const FollowersCommitment c =
        SolveFollowersCommitmentLps(game, UniformProfile(game), {0, kFollowers}, *solver);
    EXPECT_NEAR(c.leader_value, 2.0, 1e-9) << solver_name;
    EXPECT_NEAR(c.leader_strategy[0], 0.5, 1e-9) << solver_name;
    EXPECT_EQ(c.followers_profile, (std::vector<int>{1, 0})) << solver_name;
    ASSERT_EQ(c.lps.size(), 4u);
    EXPECT_EQ(c.lps[1].lp.status, SolveStatus::kInfeasible) << solver_name;  // (f0, g1)
    EXPECT_NEAR(c.lps[0].lp.leader_value, 1.0 / 3.0, 1e-9) << solver_name;
    EXPECT_NEAR(c.lps[3].lp.leader_value, 1.5, 1e-9) << solver_name;
  }
}

}  // namespace
}  // namespace gig::finite
