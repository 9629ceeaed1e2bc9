// What realised attacks leave of the network (jammed links, lost robots,
// pinned robots), as the game, the operators' program and the jammer see it,
// checked against Laplacians built here from the definition; and the
// operator's program staying feasible when an attack pushed two robots
// closer than their minimum distance.
#include <gtest/gtest.h>

#include <cmath>

#include "../../../games/mas_connectivity/src/operator_player.h"
#include "csdp_solver.h"
#include "gig/mas/network.h"
#include "gig/mas/operator_program.h"
#include "gig/mas/state.h"
#include "jamming_exact.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::RefLambda2;
using testing::RefLaplacian;

// The paper's weights of the links of `model` at `x`, skipping links in
// `skip` and links touching robot `lost` (−1: none), with robots renumbered
// without `lost`: the network an attack leaves, built from scratch.
double RefReducedLambda2(const Model& model, const Eigen::MatrixXd& x, const std::set<int>& skip,
                         int lost) {
  const testing::PaperWeight f;
  std::vector<std::pair<int, int>> edges;
  std::vector<double> w;
  auto renum = [&](int r) { return lost >= 0 && r > lost ? r - 1 : r; };
  for (size_t k = 0; k < model.links().size(); ++k) {
    const Link& l = model.links()[k];
    if (skip.count(static_cast<int>(k)) || l.i == lost || l.j == lost) continue;
    edges.emplace_back(renum(l.i), renum(l.j));
    w.push_back(f.Value((x.row(l.i) - x.row(l.j)).squaredNorm()));
  }
  return RefLambda2(RefLaplacian(model.num_robots() - (lost >= 0 ? 1 : 0), edges, w));
}

TEST(RealisedAttacks, LostRobotLeavesTheLambda2OfTheOthersNotZero) {
  auto model = testing::MakeCase1Model();
  MasState s(model->initial_positions());
  s.failed().insert(7);  // ugv.6
  const double got = Lambda2(*model, s);
  EXPECT_GT(got, 0.0);
  EXPECT_NEAR(got, RefReducedLambda2(*model, s.positions(), {}, 7), 1e-10);
  const NetworkOf net = StateNetwork(*model, s);
  EXPECT_EQ(net.alive.size(), 7u);
  for (size_t k = 0; k < model->links().size(); ++k)
    if (model->links()[k].i == 7 || model->links()[k].j == 7) EXPECT_EQ(net.weights(k), 0.0);
}

TEST(RealisedAttacks, JammedLinksAreRemovedFromTheNetwork) {
  auto model = testing::MakeCase1Model();
  MasState s(model->initial_positions());
  s.jammed() = {0, 3};
  EXPECT_NEAR(Lambda2(*model, s), RefReducedLambda2(*model, s.positions(), {0, 3}, -1), 1e-10);
}

TEST(RealisedAttacks, ChangedNetworkIsAnotherStateForFixedPointTests) {
  auto model = testing::MakeCase1Model();
  MasState a(model->initial_positions());
  MasState b = a;
  EXPECT_EQ(a.DistanceTo(b), 0.0);
  b.jammed().insert(2);
  EXPECT_TRUE(std::isinf(a.DistanceTo(b)));
  b = a;
  b.pinned().insert(1);
  EXPECT_TRUE(std::isinf(a.DistanceTo(b)));
}

TEST(RealisedAttacks, JammerSeesTheReducedNetwork) {
  auto model = testing::MakeCase1Model();
  MasState s(model->initial_positions());
  s.failed().insert(7);
  s.jammed().insert(0);
  const ExactJammer jammer(model, 1, TargetSet::kAll);
  const AttackResponse best = jammer.BestResponse(s);
  // Brute force over the links still there, on the network built from scratch.
  double truth = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < model->links().size(); ++k) {
    const Link& l = model->links()[k];
    if (l.is_protected || k == 0 || l.i == 7 || l.j == 7) continue;
    truth = std::min(truth, RefReducedLambda2(*model, s.positions(), {0, static_cast<int>(k)}, 7));
  }
  EXPECT_NEAR(best.value, truth, 1e-10);
  auto* cut = dynamic_cast<const LinkCut*>(best.action.get());
  ASSERT_NE(cut, nullptr);
  ASSERT_EQ(cut->links().size(), 1u);
  EXPECT_NE(cut->links()[0], 0);
  for (const auto& a : jammer.Actions(s)) {
    const int k = dynamic_cast<const LinkCut*>(a.get())->links()[0];
    EXPECT_FALSE(k == 0 || model->links()[k].i == 7 || model->links()[k].j == 7);
  }
}

TEST(RealisedAttacks, OperatorDoesNotMovePinnedOrLostRobots) {
  auto model = testing::MakeCase1Model();
  MasState s(model->initial_positions());
  s.pinned().insert(5);  // ugv.4
  s.failed().insert(7);  // ugv.6
  OperatorPlayer p2(model, {2, 3, 4, 5, 6, 7}, 0.2, Formulation::kLinearized);
  CsdpSolver solver{CsdpOptions{}};
  const Response r = p2.BestResponse(s, {}, solver);
  ASSERT_TRUE(IsUsable(r.solve.status)) << r.solve.solver_message;
  auto* d = dynamic_cast<const Displacement*>(r.move.get());
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->robots(), (std::vector<int>{2, 3, 4, 6}));
  EXPECT_EQ(r.details["free_dimensions"].get<int>(), 8);
  // α is a lower bound of λ₂ of the reduced network under the linearised
  // weights; at the move it is close to the true reduced λ₂ (move ≤ 0.2).
  MasState after = s;
  r.move->ApplyTo(after);
  EXPECT_EQ(after.positions().row(5), s.positions().row(5));
  EXPECT_EQ(after.positions().row(7), s.positions().row(7));
  EXPECT_GT(Lambda2(*model, after), Lambda2(*model, s));
}

TEST(RealisedAttacks, OperatorProgramIsOverTheRobotsStillThere) {
  auto model = testing::MakeCase1Model();
  MasState s(model->initial_positions());
  s.failed().insert(7);
  const NetworkOf net = StateNetwork(*model, s);
  OperatorProblem pb;
  pb.model = model.get();
  pb.positions = s.positions();
  pb.controlled = {0, 1};
  pb.formulation = Formulation::kLinearized;
  pb.removed_links = net.removed;
  pb.alive = net.alive;
  OperatorProgram built = BuildOperatorProgram(pb);
  // L + γ 11ᵀ − α I over the 7 robots left: 7 × 7; at t = 0 its largest
  // α is λ₂ of the reduced network (computed here from scratch).
  const LmiBlock& lmi = built.program.lmis()[0];
  ASSERT_EQ(lmi.constant.rows(), 7);
  EXPECT_NEAR(testing::MinEigenvalue(lmi.constant), RefReducedLambda2(*model, s.positions(), {}, 7),
              1e-10);
}

// Two robots of ugv pushed to 0.5 apart (ρ = 1): staying must be feasible,
// and the solution may not bring them closer (linearised distance).
TEST(RealisedAttacks, PairCloserThanMinimumDistanceMayNotGetCloserButStaysFeasible) {
  auto model = testing::MakeCase1Model();
  Eigen::MatrixXd x = model->initial_positions();
  x.row(4) << 1.0, 0.0, 0.0;  // ugv.3
  x.row(5) << 1.5, 0.0, 0.0;  // ugv.4, 0.5 from ugv.3
  for (Formulation f : {Formulation::kLinearized, Formulation::kPaper}) {
    OperatorProblem pb;
    pb.model = model.get();
    pb.positions = x;
    pb.controlled = {2, 3, 4, 5, 6, 7};
    pb.formulation = f;
    OperatorProgram built = BuildOperatorProgram(pb);
    // y = (α, 0) with α below λ_min of every LMI block: every constraint holds.
    Eigen::VectorXd stay = Eigen::VectorXd::Zero(built.program.num_variables());
    stay(0) = -10.0;
    EXPECT_EQ(built.program.MaxViolation(stay), 0.0);
    CsdpSolver solver{CsdpOptions{}};
    const SolveResult r = solver.Solve(built.program);
    ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
    const Eigen::MatrixXd d = DisplacementFromSolution(built, r.y);
    const Eigen::RowVector3d dx = x.row(4) - x.row(5);
    const Eigen::RowVector3d dd = d.row(2) - d.row(3);  // controlled order: ugv.3 is 3rd
    const double z_lin = dx.squaredNorm() + 2.0 * dd.dot(dx);
    EXPECT_GE(z_lin, dx.squaredNorm() - 1e-6);
  }
}

TEST(RealisedAttacks, SatisfiedPairsKeepTheirMinimumDistance) {
  // Without a violated pair the relaxation changes nothing: the move that
  // stays has slack z − ρ² in every distance constraint, as before.
  auto model = testing::MakeCase1Model();
  OperatorProblem pb;
  pb.model = model.get();
  pb.positions = model->initial_positions();
  pb.controlled = {2, 3, 4, 5, 6, 7};
  pb.formulation = Formulation::kLinearized;
  OperatorProgram built = BuildOperatorProgram(pb);
  const Eigen::VectorXd& h = built.program.inequality_rhs();
  ASSERT_GT(h.size(), 0);
  // ugv.1 (0,0) and ugv.2 (0,1.5): slack 1.5² − 1 = 1.25; ugv.1 and ugv.3
  // (1,0) exactly ρ = 1 apart: slack 0; none negative.
  EXPECT_GE(h.minCoeff(), -1e-12);
  bool found = false;
  for (Eigen::Index i = 0; i < h.size(); ++i) found = found || std::abs(h(i) - 1.25) < 1e-12;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace gig::mas
