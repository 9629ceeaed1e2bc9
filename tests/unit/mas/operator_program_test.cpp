// The operator's robust best response (paper problem Q̄ᵧᵏ) built by
// BuildOperatorProgram and solved by every SDP solver (sdp_solvers.h) on the
// paper's case 1, checked against quantities computed here from the
// positions alone, and the solvers' optima checked against each other.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>

#include "gig/mas/network.h"
#include "gig/mas/operator_program.h"
#include "gig/mas/state.h"
#include "sdp_solvers.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::MinEigenvalue;
using testing::PaperWeight;

// λ₂ restricted to 1⊥ (λ_min of L + c·11ᵀ/n: 1 is an eigenvector of L with
// eigenvalue 0, the shift moves it out of the way), which is what the LMI
// Vᵀ L V ⪰ α I bounds; equal to λ₂(L) whenever L ⪰ 0.
double Lambda2OnComplement(const Eigen::MatrixXd& l) {
  const auto n = l.rows();
  return MinEigenvalue(l + Eigen::MatrixXd::Constant(n, n, 1e3 / double(n)));
}

struct Case1Setup {
  std::shared_ptr<const Model> model = testing::MakeCase1Model();
  Eigen::MatrixXd x = model->initial_positions();
  std::vector<std::vector<int>> attacks;  // every single attackable link
  Case1Setup() {
    for (int k = 0; k < static_cast<int>(model->links().size()); ++k)
      if (!model->links()[k].is_protected) attacks.push_back({k});
  }
};

// n×3 displacement of all robots for basis coordinates t.
Eigen::MatrixXd FullDisplacement(int n, const std::vector<int>& controlled,
                                 const Eigen::MatrixXd& basis, const Eigen::VectorXd& t) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, 3);
  if (basis.cols() == 0) return d;
  const Eigen::VectorXd delta = basis * t;
  for (size_t q = 0; q < controlled.size(); ++q)
    d.row(controlled[q]).head<2>() = delta.segment<2>(2 * static_cast<long>(q)).transpose();
  return d;
}

// Linearised weights written from the paper: w′ = f(Z) + f′(Z)(Z′ − Z),
// Z′ = Z + 2(δᵢ − δⱼ)ᵀ(xᵢ − xⱼ).
Eigen::VectorXd RefLinearisedWeights(const Model& m, const Eigen::MatrixXd& x,
                                     const Eigen::MatrixXd& d) {
  const PaperWeight f;
  Eigen::VectorXd w(m.links().size());
  for (size_t k = 0; k < m.links().size(); ++k) {
    const int i = m.links()[k].i, j = m.links()[k].j;
    const Eigen::RowVector3d dx = x.row(i) - x.row(j);
    const double z = dx.squaredNorm();
    const double zl = z + 2.0 * (d.row(i) - d.row(j)).dot(dx);
    w(static_cast<long>(k)) = f.Value(z) + f.Derivative(z) * (zl - z);
  }
  return w;
}

// min over attacks of λ₂ of the linearised Laplacian Lᵉ.
double WorstLinearisedLambda2(const Case1Setup& s, const Eigen::VectorXd& w, bool* all_psd = nullptr) {
  const int n = s.model->num_robots();
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& attack : s.attacks) {
    std::vector<std::pair<int, int>> edges;
    std::vector<double> ew;
    for (size_t k = 0; k < s.model->links().size(); ++k) {
      if (std::find(attack.begin(), attack.end(), static_cast<int>(k)) != attack.end()) continue;
      edges.emplace_back(s.model->links()[k].i, s.model->links()[k].j);
      ew.push_back(w(static_cast<long>(k)));
    }
    const Eigen::MatrixXd l = testing::RefLaplacian(n, edges, ew);
    const double v = Lambda2OnComplement(l);
    if (all_psd && v < 0) *all_psd = false;
    if (v >= 0) EXPECT_NEAR(v, testing::RefLambda2(l), 1e-10);
    worst = std::min(worst, v);
  }
  return worst;
}

struct Param {
  const char* name;
  std::vector<int> controlled;
  Formulation formulation;
};

// A case 1 program and the solver (by name) that solves it.
class OperatorSdp : public ::testing::TestWithParam<std::tuple<Param, std::string>> {};

OperatorProgram BuildCase1Program(const Case1Setup& s, const Param& param, double max_move) {
  OperatorProblem pb;
  pb.model = s.model.get();
  pb.positions = s.x;
  pb.controlled = param.controlled;
  pb.max_move = max_move;
  pb.formulation = param.formulation;
  pb.attacks.assign(s.attacks.begin(), s.attacks.end());  // link cuts
  return BuildOperatorProgram(pb);
}

TEST_P(OperatorSdp, SolutionIsTheRobustLinearisedOptimumAndKeepsTrueDistances) {
  const Param& param = std::get<0>(GetParam());
  const Case1Setup s;
  const Model& model = *s.model;
  const int n = model.num_robots();
  const double max_move = 0.2;

  const OperatorProgram built = BuildCase1Program(s, param, max_move);
  ASSERT_EQ(s.attacks.size(), 19u);
  EXPECT_EQ(built.attack_blocks, 19);
  const int p = static_cast<int>(built.basis.cols());
  ASSERT_EQ(built.basis.rows(), 2 * static_cast<long>(param.controlled.size()));
  ASSERT_EQ(built.program.num_variables(), 1 + p);
  if (param.formulation == Formulation::kPaper && param.controlled.size() == 2) EXPECT_EQ(p, 2);
  if (param.formulation == Formulation::kLinearized) EXPECT_EQ(p, built.basis.rows());

  const SolveResult r =
      gig::testing_solvers::MakeSdpSolver(std::get<1>(GetParam()))->Solve(built.program);
  // (a)
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << ToString(r.status) << ": " << r.solver_message;
  ASSERT_EQ(r.y.size(), 1 + p);
  const double alpha = r.y(0);
  const Eigen::VectorXd t = r.y.tail(p);

  // (f)
  EXPECT_LE(built.program.MaxViolation(r.y), 1e-6);

  // (b) α is the worst case over the attacks of λ₂ of the linearised Laplacian.
  const Eigen::MatrixXd d = FullDisplacement(n, param.controlled, built.basis, t);
  const Eigen::VectorXd wl = RefLinearisedWeights(model, s.x, d);
  EXPECT_LT((LinearisedWeights(model, s.x, d) - wl).cwiseAbs().maxCoeff(), 1e-12);
  bool all_psd = true;
  const double worst = WorstLinearisedLambda2(s, wl, &all_psd);
  EXPECT_TRUE(all_psd);
  EXPECT_NEAR(alpha, worst, 1e-6);
  // Staying put is feasible, so the optimum is at least the robust λ₂ of today.
  const Eigen::VectorXd w0 = RefLinearisedWeights(model, s.x, Eigen::MatrixXd::Zero(n, 3));
  const double stay = WorstLinearisedLambda2(s, w0);
  EXPECT_GE(alpha, stay - 1e-7);
  EXPECT_GT(alpha, stay + 1e-4) << "the player should be able to improve on case 1";

  // (c) No feasible random perturbation of t does better.
  std::mt19937 rng(99);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  // Linear inequalities (minimum distances) active at the optimum: some pairs
  // start exactly at their minimum distance, so those constraints are
  // homogeneous half-spaces that no shrinking relaxes.
  const Eigen::MatrixXd& g = built.program.inequality_matrix();
  const Eigen::VectorXd slack = built.program.inequality_rhs() - g * r.y;
  Eigen::MatrixXd active(0, p);
  for (Eigen::Index row = 0; row < g.rows(); ++row)
    if (slack(row) < 1e-6) {
      active.conservativeResize(active.rows() + 1, Eigen::NoChange);
      active.bottomRows(1) = g.row(row).tail(p);
    }
  // The solver's t satisfies them only to its tolerance (≈1e-9), so a
  // strictly feasible sample must step inwards: `inward` decreases every
  // active row by the same amount; `along_faces` projects on null(active).
  Eigen::MatrixXd along_faces = Eigen::MatrixXd::Identity(p, p);
  Eigen::VectorXd inward = Eigen::VectorXd::Zero(p);
  if (active.rows() > 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(active, Eigen::ComputeFullU | Eigen::ComputeFullV);
    int rank = 0;
    for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k)
      if (svd.singularValues()(k) > 1e-9 * svd.singularValues()(0)) ++rank;
    const Eigen::MatrixXd nv = svd.matrixV().rightCols(p - rank);
    along_faces = nv * nv.transpose();
    inward = -svd.solve(Eigen::VectorXd::Ones(active.rows()));
    inward /= inward.norm();
  }
  int feasible = 0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::VectorXd u(p);
    for (auto& v : u) v = gauss(rng);
    if (k % 4 == 3) {  // a quarter slide along the active faces, slightly inwards
      u = along_faces * u;
      if (u.norm() > 1e-12) u.normalize();
      u = (u + inward).eval();
    }
    if (u.norm() < 1e-12) continue;
    u.normalize();
    // Even samples: a pure perturbation of the optimum (at the boundary of the
    // active constraints, so only some are feasible). Odd samples: pulled
    // towards the feasible point t = 0 by a factor s first, then perturbed by
    // less than the move-limit margin that this opens (in any direction, or
    // along the active distance constraints).
    double shrink = 0.0, eps = std::pow(10.0, -6.0 + 3.0 * unif(rng));
    if (k % 2 == 1) {
      shrink = std::pow(10.0, -5.0 + 3.5 * unif(rng));
      eps = shrink * max_move * std::pow(10.0, -2.0 + 2.0 * unif(rng));
    }
    Eigen::VectorXd y(1 + p);
    y(0) = -1e3;  // the attack LMIs then hold whatever t is
    y.tail(p) = (1.0 - shrink) * t + eps * u;
    if (built.program.MaxViolation(y) > 0.0) continue;
    ++feasible;
    const Eigen::MatrixXd dk = FullDisplacement(n, param.controlled, built.basis, y.tail(p));
    EXPECT_LE(WorstLinearisedLambda2(s, RefLinearisedWeights(model, s.x, dk)), alpha + 1e-7)
        << "perturbation " << k << " eps " << eps << " shrink " << shrink;
  }
  EXPECT_GT(feasible, 400);

  // (d) Move limits, altitudes, other robots fixed.
  const Eigen::MatrixXd deltas = DisplacementFromSolution(built, r.y);
  ASSERT_EQ(deltas.rows(), static_cast<long>(param.controlled.size()));
  MasState state(s.x);
  Displacement(param.controlled, deltas, {}).ApplyTo(state);
  const Eigen::MatrixXd& xn = state.positions();
  std::vector<bool> is_controlled(n, false);
  for (int c : param.controlled) is_controlled[c] = true;
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::RowVector3d move = xn.row(i) - s.x.row(i);
    EXPECT_LE(move.norm(), max_move + 1e-7) << "robot " << i;
    EXPECT_EQ(xn(i, 2), s.x(i, 2)) << "robot " << i << " changed altitude";
    EXPECT_LT((move - d.row(i)).norm(), 1e-12) << "robot " << i;
    if (!is_controlled[i]) EXPECT_EQ(move.norm(), 0.0) << "robot " << i << " is not the player's";
    largest = std::max(largest, move.norm());
  }
  EXPECT_GT(largest, 1e-3);

  // (e) True minimum distances at the new positions; Z′ ≤ true Z.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!is_controlled[i] && !is_controlled[j]) continue;
      const double rho = model.MinDistance(i, j);
      const Eigen::RowVector3d dx = s.x.row(i) - s.x.row(j);
      const double zl = dx.squaredNorm() + 2.0 * (d.row(i) - d.row(j)).dot(dx);
      const double z_true = (xn.row(i) - xn.row(j)).squaredNorm();
      EXPECT_GE(zl, rho * rho - 1e-7) << i << "-" << j;
      EXPECT_LE(zl, z_true + 1e-12) << i << "-" << j;
      EXPECT_GE(z_true, rho * rho - 1e-7) << i << "-" << j;
    }

  // Paper formulation: the EDM condition −C Z′ C ⪰ 0 holds at the move.
  if (param.formulation == Formulation::kPaper) {
    const Eigen::MatrixXd edm = EdmMatrix(s.x, d);
    EXPECT_GE(MinEigenvalue(edm), -1e-7);
  }
}

const Param kCase1Params[] = {Param{"P1_paper", {0, 1}, Formulation::kPaper},
                              Param{"P1_linearized", {0, 1}, Formulation::kLinearized},
                              Param{"P2_paper", {2, 3, 4, 5, 6, 7}, Formulation::kPaper},
                              Param{"P2_linearized", {2, 3, 4, 5, 6, 7}, Formulation::kLinearized}};

INSTANTIATE_TEST_SUITE_P(
    Case1, OperatorSdp,
    ::testing::Combine(::testing::ValuesIn(kCase1Params),
                       ::testing::ValuesIn(gig::testing_solvers::SdpSolverNames())),
    [](const ::testing::TestParamInfo<std::tuple<Param, std::string>>& info) {
      return std::string(std::get<0>(info.param).name) + "_" + std::get<1>(info.param);
    });

// Every solver reaches the same optimum α (to 1e-6) on every case 1
// program, and the same robust λ₂ at its own move.
TEST(OperatorSdpCrossCheck, AllSolversAgreeOnCase1Optima) {
  const Case1Setup s;
  for (const Param& param : kCase1Params) {
    const OperatorProgram built = BuildCase1Program(s, param, 0.2);
    double first = std::numeric_limits<double>::quiet_NaN();
    for (const std::string& name : gig::testing_solvers::SdpSolverNames()) {
      const SolveResult r = gig::testing_solvers::MakeSdpSolver(name)->Solve(built.program);
      ASSERT_EQ(r.status, SolveStatus::kOptimal) << param.name << " " << name << ": " << r.solver_message;
      if (std::isnan(first))
        first = r.objective;
      else
        EXPECT_NEAR(r.objective, first, 1e-6) << param.name << " " << name;
    }
  }
}

}  // namespace
}  // namespace gig::mas
