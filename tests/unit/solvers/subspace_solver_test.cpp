// The subspace solver (plugins/solvers/subspace) on random eigenvalue
// programs with large blocks, against CSDP on the whole program: the same
// optimum to 1e-6 and a solution that meets every constraint to 1e-6; the
// parts it is made of (LAPACK's lowest eigenpairs against Eigen's solver, the
// basis extension, the restriction as a relaxation); infeasible programs; the
// fall-back to the whole program; and the plugin's options through the registry.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <memory>
#include <random>
#include <string>

#include "csdp_solver.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "lowest_eigenpairs.h"
#include "restricted_program.h"
#include "sdp_solvers.h"
#include "feasible_value.h"
#include "subspace_solver.h"
#include "sparse_block_check.h"
#include "solver_from_yaml.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using testing_solvers::Plugins;
using testing_solvers::SolverFromYaml;

// A weighted random graph's Laplacian plus γ11ᵀ on n nodes (edge probability
// `density`), and p variables, each moving the weights of a few edges:
//   max α  s.t.  L(w + Σᵢ tᵢ gᵢ) + γ11ᵀ − αI ⪰ 0 (one block per cut edge set),
//                ‖t‖₂ ≤ 1,  tᵢ ≤ 0.3.
// It has the structure of the operator's program (few variables, one large
// block per attack, a cone).
ConvexProgram RandomConnectivityProgram(unsigned seed, int n, int p, double density, int blocks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Edge {
    int a, b;
    double w;
    std::vector<std::pair<int, double>> g;
  };
  std::vector<Edge> edges;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (b == a + 1 || unit(rng) < density) edges.push_back({a, b, 0.2 + unit(rng), {}});
  std::uniform_int_distribution<int> any_edge(0, static_cast<int>(edges.size()) - 1);
  for (int t = 0; t < p; ++t)
    for (int k = 0; k < 3; ++k) edges[any_edge(rng)].g.emplace_back(1 + t, 0.4 * (unit(rng) - 0.5));
  ConvexProgram program(1 + p);
  program.objective()(0) = 1.0;
  const double gamma = 4.0;
  for (int block = 0; block < blocks; ++block) {
    const int cut = block == 0 ? -1 : any_edge(rng);
    LmiBlock lmi;
    lmi.constant = Eigen::MatrixXd::Constant(n, n, gamma / n);
    std::vector<std::vector<Eigen::Triplet<double>>> entries(1 + p);
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      if (e == cut) continue;
      const Edge& edge = edges[e];
      lmi.constant(edge.a, edge.a) += edge.w;
      lmi.constant(edge.b, edge.b) += edge.w;
      lmi.constant(edge.a, edge.b) -= edge.w;
      lmi.constant(edge.b, edge.a) -= edge.w;
      for (const auto& [t, g] : edge.g) {
        entries[t].emplace_back(edge.a, edge.a, g);
        entries[t].emplace_back(edge.b, edge.b, g);
        entries[t].emplace_back(edge.a, edge.b, -g);
        entries[t].emplace_back(edge.b, edge.a, -g);
      }
    }
    lmi.coefficients.resize(1 + p);
    SparseMatrix identity(n, n);
    identity.setIdentity();
    lmi.coefficients[0] = -identity;
    for (int t = 1; t <= p; ++t) {
      lmi.coefficients[t].resize(n, n);
      lmi.coefficients[t].setFromTriplets(entries[t].begin(), entries[t].end());
    }
    lmi.label = "block " + std::to_string(block);
    program.AddLmi(std::move(lmi));
  }
  SecondOrderCone cone;
  cone.a = Eigen::MatrixXd::Zero(p, 1 + p);
  cone.a.rightCols(p).setIdentity();
  cone.b = Eigen::VectorXd::Zero(p);
  cone.g = Eigen::VectorXd::Zero(1 + p);
  cone.h = 1.0;
  program.AddCone(cone);
  for (int t = 1; t <= p; ++t) program.AddInequality(ConvexProgram::Terms{{t, 1.0}}, 0.3);
  return program;
}

// "csdp", "sdpa": the restricted programs by that solver; "small_blocks": by
// the small-block method, CSDP behind it.
SubspaceSolver MakeSubspace(SubspaceOptions options, const std::string& inner = "csdp") {
  options.small_blocks = inner == "small_blocks";
  const std::string solver = options.small_blocks ? "csdp" : inner;
  return SubspaceSolver(testing_solvers::MakeSdpSolver(solver), solver, options);
}

// The inner solvers, and the small-block method.
// `got` has CSDP's optimum `want` to 1e-6, at a point that keeps every row
// and every block positive semidefinite (its least eigenvalue, by Eigen).
void ExpectCsdpsOptimumAtAFeasiblePoint(const ConvexProgram& program, const SolveResult& want,
                                        const SolveResult& got) {
  ASSERT_EQ(want.status, SolveStatus::kOptimal) << want.solver_message;
  ASSERT_TRUE(IsUsable(got.status)) << got.solver_message;
  EXPECT_NEAR(got.objective, want.objective, 1e-6) << got.solver_message;
  EXPECT_LT(program.MaxViolation(got.y), 1e-6) << got.solver_message;
  for (const LmiBlock& block : program.lmis()) {
    const Eigen::MatrixXd f = sdp::BlockAt(block, got.y);
    const double scale = std::max(1.0, block.constant.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(f, Eigen::EigenvaluesOnly);
    EXPECT_GE(eig.eigenvalues()(0), -1e-12 * scale) << block.label << ": " << got.solver_message;
  }
}

std::vector<std::string> RestrictedSolvers() {
  std::vector<std::string> names = testing_solvers::SdpSolverNames();
  names.push_back("small_blocks");
  return names;
}

TEST(LowestEigenpairs, AreEigensLowestOnRandomMatrices) {
  std::mt19937 rng(3);
  for (int n : {1, 7, 60}) {
    const Eigen::MatrixXd m = RandomSymmetric(n, rng);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> want(m);
    Eigen::MatrixXd copy = m;
    const int q = std::min(n, 5);
    const sdp::Eigenpairs got = sdp::LowestEigenpairs(copy, q);
    ASSERT_EQ(got.values.size(), q);
    for (int k = 0; k < q; ++k) {
      EXPECT_NEAR(got.values(k), want.eigenvalues()(k), 1e-10);
      EXPECT_LT((m * got.vectors.col(k) - got.values(k) * got.vectors.col(k)).norm(), 1e-9);
    }
    EXPECT_LT((got.vectors.transpose() * got.vectors - Eigen::MatrixXd::Identity(q, q)).norm(), 1e-10);
  }
  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(3, 3);
  bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sdp::LowestEigenpairs(bad, 1), SolverError);
}

TEST(ExtendBasis, AddsOrthonormalColumnsAndDropsThoseInTheSpan) {
  std::mt19937 rng(4);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(RandomSymmetric(10, rng)).householderQ();
  const Eigen::MatrixXd basis = q.leftCols(3);
  Eigen::MatrixXd added(10, 3);
  added.col(0) = basis * Eigen::Vector3d(1, 2, 3);  // in the span: dropped
  added.col(1) = q.col(5) + basis.col(0);
  added.col(2) = q.col(7);
  const Eigen::MatrixXd out = sdp::ExtendBasis(basis, added);
  ASSERT_EQ(out.cols(), 5);
  EXPECT_EQ(out.leftCols(3), basis);
  EXPECT_LT((out.transpose() * out - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-12);
  EXPECT_LT((out.col(3).cwiseAbs() - q.col(5).cwiseAbs()).norm(), 1e-12);
}

// With a whole basis the restriction is the program (rotated); with part of
// one, a relaxation: its optimum is at least the program's.
TEST(RestrictedProgram, IsTheProgramWithAWholeBasisAndARelaxationWithPart) {
  ConvexProgram program = RandomConnectivityProgram(5, 30, 6, 0.2, 2);
  program.AddEquality(ConvexProgram::Terms{{1, 1.0}, {2, -1.0}}, 0.0);  // copied too: t₁ = t₂
  CsdpSolver csdp;
  const SolveResult whole = csdp.Solve(program);
  ASSERT_EQ(whole.status, SolveStatus::kOptimal) << whole.solver_message;
  std::mt19937 rng(6);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(RandomSymmetric(30, rng)).householderQ();
  const ConvexProgram restricted = sdp::RestrictedProgram(program, {q, q});
  EXPECT_EQ(restricted.num_equalities(), 1);
  EXPECT_EQ(restricted.num_inequalities(), program.num_inequalities());
  EXPECT_EQ(restricted.cones().size(), program.cones().size());
  const SolveResult rotated = csdp.Solve(restricted);
  ASSERT_EQ(rotated.status, SolveStatus::kOptimal) << rotated.solver_message;
  EXPECT_NEAR(rotated.y(1), rotated.y(2), 1e-7);
  EXPECT_NEAR(rotated.objective, whole.objective, 1e-7);
  const SolveResult part = csdp.Solve(sdp::RestrictedProgram(program, {q.leftCols(4), Eigen::MatrixXd()}));
  ASSERT_EQ(part.status, SolveStatus::kOptimal) << part.solver_message;
  EXPECT_GE(part.objective, whole.objective - 1e-8);
}

class SubspaceSolverRandom : public ::testing::TestWithParam<std::string> {};

// The optimum equals CSDP's on the whole program, and it is a feasible
// point's: every LMI block holds at the returned y (to rounding, checked with
// Eigen's solver, not the one the solver used), so its value is at most the
// optimum, and the restriction's dual bound is at least any feasible value,
// CSDP's on the whole program among them (to CSDP's own tolerance). Before,
// y held the blocks only to the stopping tolerance, and its value, the
// restriction's, could come out below a feasible value (the inner solver's
// gap).
TEST_P(SubspaceSolverRandom, SameOptimumAsTheWholeProgramAtAFeasiblePoint) {
  CsdpSolver csdp;
  SubspaceOptions options;
  options.min_block = 20;
  options.remember = false;
  SubspaceSolver subspace = MakeSubspace(options, GetParam());
  int restricted_solves = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const int n = seed % 2 ? 40 : 90;
    const ConvexProgram program = RandomConnectivityProgram(seed, n, 2 + 3 * static_cast<int>(seed), 0.08,
                                                            1 + static_cast<int>(seed % 3));
    SCOPED_TRACE("seed " + std::to_string(seed));
    const SolveResult want = csdp.Solve(program);
    const SolveResult got = subspace.Solve(program);
    ExpectCsdpsOptimumAtAFeasiblePoint(program, want, got);
    if (HasFatalFailure()) return;
    EXPECT_NEAR(got.objective, program.objective().dot(got.y), 1e-15);
    EXPECT_LE(got.objective, got.dual_objective + 1e-12) << got.solver_message;
    EXPECT_LE(want.objective, got.dual_objective + 1e-7) << got.solver_message;
    if (got.solver_message.find("whole program") == std::string::npos) ++restricted_solves;
  }
  // The method, not its fall-back, solved them.
  EXPECT_EQ(restricted_solves, 8);
}

// The value is lowered only where that keeps the program's other rows: a
// program whose maximised variable also enters a cone is not an eigenvalue
// program.
TEST(FeasibleValue, FindsTheEigenvalueFormOnlyWhereLoweringKeepsEveryRow) {
  const ConvexProgram program = RandomConnectivityProgram(3, 30, 4, 0.1, 2);
  const auto form = sdp::FindEigenvalueForm(program);
  ASSERT_TRUE(form.has_value());
  EXPECT_EQ(form->variable, 0);
  EXPECT_EQ(form->shift_per_unit, std::vector<double>(2, 1.0));
  EXPECT_DOUBLE_EQ(sdp::DescentForFeasibility(*form, {0.5, 2.0}), 2.0);
  ConvexProgram with_floor = program;
  with_floor.AddInequality(ConvexProgram::Terms{{0, -1.0}}, 0.0);  // α ≥ 0: lowering α may break it
  EXPECT_FALSE(sdp::FindEigenvalueForm(with_floor).has_value());
  ConvexProgram two_objectives = program;
  two_objectives.objective()(1) = 1.0;
  EXPECT_FALSE(sdp::FindEigenvalueForm(two_objectives).has_value());
}

// The sparse checks (sparse_block_check.h) against Eigen's dense solver on
// random sparse blocks L(w) + γ11ᵀ − αI: the split recovers F0, the lowest
// eigenvalues agree, and the inertia certificate says λ_min ≥ −ε exactly
// when the dense λ_min does, with λ_min placed just above and just below −ε;
// the restriction built from the split is the one from the dense F0.
TEST(SparseBlockCheck, AgreesWithTheDenseSolverOnRandomSparseBlocks) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const int n = seed % 2 ? 120 : 260;
    const ConvexProgram program = RandomConnectivityProgram(seed, n, 3, 0.02, 1);
    const LmiBlock& block = program.lmis()[0];
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto split = sdp::SplitSparseRankOne(block, 0.05);
    ASSERT_TRUE(split.has_value());
    const Eigen::MatrixXd rebuilt =
        Eigen::MatrixXd(split->base) + Eigen::MatrixXd::Constant(n, n, split->gamma);
    EXPECT_LT((rebuilt - block.constant).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_FALSE(sdp::SplitSparseRankOne(block, 0.001).has_value());  // too dense for that limit
    // The restriction from the split equals the one from the dense F0.
    std::mt19937 rng(seed);
    const Eigen::MatrixXd basis =
        Eigen::HouseholderQR<Eigen::MatrixXd>(RandomSymmetric(n, rng)).householderQ() *
        Eigen::MatrixXd::Identity(n, 7);
    const ConvexProgram from_dense = sdp::RestrictedProgram(program, {basis});
    const ConvexProgram from_split = sdp::RestrictedProgram(program, {basis}, {split});
    EXPECT_LT((from_split.lmis()[0].constant - from_dense.lmis()[0].constant).cwiseAbs().maxCoeff(), 1e-12);

    Eigen::VectorXd y = Eigen::VectorXd::Zero(4);
    y(1) = 0.3, y(2) = -0.2, y(3) = 0.1;
    const Eigen::MatrixXd f_no_alpha = sdp::BlockAt(block, y);
    const double lowest_no_alpha = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(
                                       f_no_alpha, Eigen::EigenvaluesOnly).eigenvalues()(0);
    const double eps = 1e-6;
    // α places λ_min at −ε ± δ (the block's coefficient of α is −I).
    for (double offset : {-1e-4, 1e-4, -1e-8, 1e-8, 0.3}) {
      y(0) = lowest_no_alpha + eps + offset;
      const Eigen::MatrixXd f = sdp::BlockAt(block, y);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> want(f);
      const SparseMatrix s = sdp::SparsePartAt(*split, block, y);
      EXPECT_LT((Eigen::MatrixXd(s) + Eigen::MatrixXd::Constant(n, n, split->gamma) - f).cwiseAbs().maxCoeff(),
                1e-13);
      const auto holds = sdp::HoldsAbove(s, split->gamma, eps);
      ASSERT_TRUE(holds.has_value()) << "offset " << offset;
      EXPECT_EQ(*holds, want.eigenvalues()(0) >= -eps) << "offset " << offset;
      EXPECT_EQ(*holds, offset <= 0.0) << "offset " << offset;
      // The rank one decides too: with γ' = α/(2n) F's eigenvalue along 1 is
      // −α/2 (violated), with γ' = 0 S alone; against the dense λ_min of S + γ'11ᵀ.
      for (double other_gamma : {0.5 * y(0) / n, 0.0}) {
        const Eigen::MatrixXd g = Eigen::MatrixXd(s) + Eigen::MatrixXd::Constant(n, n, other_gamma);
        const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(g, Eigen::EigenvaluesOnly)
                                  .eigenvalues()(0);
        const auto other = sdp::HoldsAbove(s, other_gamma, eps);
        ASSERT_TRUE(other.has_value()) << "γ " << other_gamma << ", offset " << offset;
        EXPECT_EQ(*other, lowest >= -eps) << "γ " << other_gamma << ", offset " << offset;
        EXPECT_FALSE(*other);  // α > ε here: the eigenvalue along 1 is below −ε
      }
      const auto got = sdp::LowestSparseEigenpairs(s, split->gamma, 6);
      ASSERT_TRUE(got.has_value());
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(got->values(k), want.eigenvalues()(k), 1e-9) << "k " << k;
        EXPECT_LT((f * got->vectors.col(k) - got->values(k) * got->vectors.col(k)).norm(), 1e-7);
      }
    }
  }
}

// The solver with its checks sparse gives CSDP's optimum at a feasible
// point, as with dense checks, and the sparse checks were used.
TEST(SubspaceSolver, SparseChecksGiveTheSameOptimumAtAFeasiblePoint) {
  CsdpSolver csdp;
  SubspaceOptions options;
  options.min_block = 20;
  options.remember = false;
  options.sparse_checks_from = 20;
  SubspaceSolver subspace = MakeSubspace(options, "small_blocks");
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const int n = seed % 2 ? 80 : 150;
    const ConvexProgram program = RandomConnectivityProgram(seed, n, 2 + 3 * static_cast<int>(seed), 0.02,
                                                            1 + static_cast<int>(seed % 3));
    SCOPED_TRACE("seed " + std::to_string(seed));
    const SolveResult want = csdp.Solve(program);
    const SolveResult got = subspace.Solve(program);
    ExpectCsdpsOptimumAtAFeasiblePoint(program, want, got);
    if (HasFatalFailure()) return;
    EXPECT_EQ(got.solver_message.find(" 0 sparse"), std::string::npos) << got.solver_message;
    EXPECT_EQ(got.solver_message.find("whole program"), std::string::npos) << got.solver_message;
  }
}

// Sparse, nearly path-like graphs: λ₂ of about 1e-2 against degrees of
// some units. The tolerance relative to max |F0| alone lets the final point
// violate a block by up to 1e-8 · max |F0|, and α comes down by that: on
// seed 3, 2.3e-6 of α. Held to `value_tolerance` of α as well, the
// certificate brackets the optimum to 1e-6 of it: the value is a feasible
// point's (checked here with Eigen) and the dual bound is above the optimum.
// CSDP's own point on these programs violates its blocks by up to 1.4e-6 of
// α, so against CSDP the value is held to 1e-6 plus CSDP's largest violation.
TEST(SubspaceSolver, AnEigenvalueProgramsValueIsCertifiedRelativeToItself) {
  CsdpSolver csdp;
  for (const int sparse_from : {100000, 20}) {
    SubspaceOptions options;
    options.min_block = 20;
    options.remember = false;
    options.sparse_checks_from = sparse_from;
    SubspaceSolver subspace = MakeSubspace(options, "small_blocks");
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const int n = seed % 2 ? 120 : 200;
      const ConvexProgram program = RandomConnectivityProgram(seed, n, 3 + 2 * static_cast<int>(seed), 0.005,
                                                              1 + static_cast<int>(seed % 2));
      SCOPED_TRACE("seed " + std::to_string(seed) + ", sparse checks from " + std::to_string(sparse_from));
      const SolveResult want = csdp.Solve(program);
      const SolveResult got = subspace.Solve(program);
      ExpectCsdpsOptimumAtAFeasiblePoint(program, want, got);
      if (HasFatalFailure()) return;
      const double alpha = std::abs(got.objective);
      EXPECT_LE(got.dual_objective - got.objective, 1e-6 * alpha) << got.solver_message;
      EXPECT_NEAR(got.objective, want.objective, 1e-6 * alpha + program.MaxViolation(want.y))
          << got.solver_message;
      EXPECT_EQ(got.solver_message.find("whole program"), std::string::npos) << got.solver_message;
      if (sparse_from == 20)
        EXPECT_EQ(got.solver_message.find(" 0 sparse"), std::string::npos) << got.solver_message;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(InnerSolvers, SubspaceSolverRandom,
                         ::testing::ValuesIn(RestrictedSolvers()),
                         testing_solvers::SolverName());

TEST(SubspaceSolver, StartsFromOneVectorAndRemembersTheSubspace) {
  const ConvexProgram program = RandomConnectivityProgram(21, 80, 12, 0.06, 2);
  CsdpSolver csdp;
  const SolveResult want = csdp.Solve(program);
  ASSERT_EQ(want.status, SolveStatus::kOptimal) << want.solver_message;
  SubspaceOptions options;
  options.min_block = 20;
  options.initial_vectors = 1;
  SubspaceSolver subspace = MakeSubspace(options);
  const SolveResult first = subspace.Solve(program);
  ASSERT_TRUE(IsUsable(first.status)) << first.solver_message;
  EXPECT_NEAR(first.objective, want.objective, 1e-6);
  EXPECT_EQ(first.solver_message.find("subspace: 1 rounds"), std::string::npos)
      << "one vector was enough: the test shows nothing: " << first.solver_message;
  // The same program again: the remembered subspace holds at once.
  const SolveResult again = subspace.Solve(program);
  ASSERT_TRUE(IsUsable(again.status)) << again.solver_message;
  EXPECT_NEAR(again.objective, want.objective, 1e-6);
  EXPECT_EQ(again.solver_message.rfind("subspace: 1 rounds", 0), 0u) << again.solver_message;
}

TEST(SubspaceSolver, AnInfeasibleRestrictionMeansAnInfeasibleProgram) {
  // −I − y² … : F(y) = −I + y·0 ⪰ 0 has no solution, nor has any restriction.
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  LmiBlock block;
  block.constant = -Eigen::MatrixXd::Identity(30, 30);
  block.coefficients.assign(1, SparseMatrix(30, 30));
  program.AddLmi(block);
  program.AddInequality(ConvexProgram::Terms{{0, 1.0}}, 1.0);
  SubspaceOptions options;
  options.min_block = 20;
  for (const char* restricted_by : {"csdp", "small_blocks"}) {
    SubspaceSolver subspace = MakeSubspace(options, restricted_by);
    const SolveResult r = subspace.Solve(program);
    EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
    EXPECT_NE(r.solver_message.find("infeasible"), std::string::npos) << r.solver_message;
  }
}

// A restriction the small-block method cannot solve (F(y) = (y − 1)I ⪰ 0
// with y ≤ 0.5: infeasible, which it does not decide) goes to the inner
// solver, which finds it infeasible.
TEST(SubspaceSolver, TheInnerSolverDecidesWhatTheSmallBlockMethodDoesNotSolve) {
  ConvexProgram program(1);
  program.objective()(0) = 1.0;
  SparseMatrix identity(30, 30);
  identity.setIdentity();
  program.AddLmi({-Eigen::MatrixXd::Identity(30, 30), {identity}, "shifted"});
  program.AddInequality(ConvexProgram::Terms{{0, 1.0}}, 0.5);
  SubspaceOptions options;
  options.min_block = 20;
  SubspaceSolver subspace = MakeSubspace(options, "small_blocks");
  const SolveResult r = subspace.Solve(program);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.solver_message;
  EXPECT_NE(r.solver_message.find("small-block method: "), std::string::npos) << r.solver_message;
  EXPECT_NE(r.solver_message.find("; csdp: "), std::string::npos) << r.solver_message;
}

TEST(SubspaceSolver, SolvesTheWholeProgramWhenTheRoundsRunOut) {
  const ConvexProgram program = RandomConnectivityProgram(22, 60, 10, 0.08, 1);
  CsdpSolver csdp;
  const SolveResult want = csdp.Solve(program);
  SubspaceOptions options;
  options.min_block = 20;
  options.initial_vectors = 1;
  options.max_rounds = 1;
  SubspaceSolver subspace = MakeSubspace(options);
  const SolveResult r = subspace.Solve(program);
  ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
  EXPECT_NE(r.solver_message.find("the whole program after 1 rounds (no convergence"), std::string::npos)
      << r.solver_message;
  EXPECT_NEAR(r.objective, want.objective, 1e-7);
}

TEST(SubspaceSolver, HandsSmallProgramsToTheInnerSolver) {
  const ConvexProgram program = RandomConnectivityProgram(23, 12, 3, 0.3, 1);
  SubspaceSolver subspace = MakeSubspace(SubspaceOptions{});
  const SolveResult r = subspace.Solve(program);
  ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
  EXPECT_EQ(r.solver_message.rfind("subspace: no block of side 300 or more, csdp: ", 0), 0u)
      << r.solver_message;
  EXPECT_NEAR(r.objective, CsdpSolver().Solve(program).objective, 1e-9);
}

TEST(SubspacePlugin, TakesItsOptionsAndRefusesBadOnes) {
  const ConvexProgram program = RandomConnectivityProgram(24, 40, 5, 0.1, 1);
  const double truth = CsdpSolver().Solve(program).objective;
  // The restricted programs by the small-block method (the default), or by
  // the inner solver.
  for (const char* small_blocks : {"true", "false"}) {
    auto solver = SolverFromYaml(std::string("solver: {plugin: subspace, min_block: 20, small_blocks: ") +
                                 small_blocks + ", inner: {plugin: csdp}}");
    const SolveResult r = AsConic(*solver).Solve(program);
    ASSERT_TRUE(IsUsable(r.status)) << r.solver_message;
    const char* said = std::string(small_blocks) == "true" ? ", small-block method: " : ", csdp: ";
    EXPECT_NE(r.solver_message.find(said), std::string::npos) << r.solver_message;
    EXPECT_NEAR(r.objective, truth, 1e-6);
  }
  EXPECT_THROW(SolverFromYaml("solver: {plugin: subspace, inner: {plugin: subspace}}"), ConfigError);
  EXPECT_THROW(SolverFromYaml("solver: {plugin: subspace, tolerance: 0}"), ConfigError);
  EXPECT_THROW(SolverFromYaml("solver: {plugin: subspace, min_block: 1}"), ConfigError);
  EXPECT_THROW(SolverFromYaml("solver: {plugin: subspace, inner: {plugin: ipopt}}"), ConfigError);
}

}  // namespace
}  // namespace gig
