// What each solver plans to hold while it solves a program of a described
// shape (gig/program_memory.h): at least what its own code allocates, in the
// order measured (SDPA above CSDP; the subspace solver, which holds the large
// blocks once, far below both), "auto" as the solver it would pick, and, on
// a real solve, at least the peak resident memory the solve adds and not
// half again as much.
#include <gtest/gtest.h>
#include <malloc.h>

#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "csdp_solver.h"
#include "gig/program_memory.h"
#include "sdpa_solver.h"
#include "size_switch_solver.h"
#include "subspace_solver.h"
#include "test_programs.h"

namespace gig {
namespace GIG_TEST_LOCAL {

constexpr double kMiB = 1024.0 * 1024.0;

// An operator's program at the first scenario round (games/mas_connectivity,
// OperatorProgramShape): 2 blocks of `robots` rows, 2 moves per controlled
// robot, a move-limit cone each, a few distance rows.
ProgramShape OperatorLike(double robots, double controlled, double links) {
  ProgramShape s;
  s.variables = 1.0 + 2.0 * controlled;
  s.lmis.push_back({robots, robots + 16.0 * links, 2.0});
  s.cones.push_back({2.0, 2.0, 0.0, controlled});
  s.inequalities = 100.0;
  s.inequality_nonzeros = 400.0;
  return s;
}

std::shared_ptr<ConicSolver> Subspace(std::shared_ptr<ConicSolver> inner) {
  return std::make_shared<SubspaceSolver>(std::move(inner), "inner", SubspaceOptions{});
}

TEST(SolverWorkingMemory, CsdpPlansAtLeastTheCopiesItsDriverAllocates) {
  const ProgramShape shape = OperatorLike(1000, 200, 6000);
  // RunCsdp (csdp_solver.cpp) allocates per matrix block C, X, Z, work1–3,
  // Zi, dZ, dX in full and 4 packed halves, and O over the variables.
  const double blocks = 2.0 * 1000 * 1000 + 200.0 * 3 * 3;
  const double floor = 8.0 * 11.0 * blocks + 8.0 * shape.variables * shape.variables;
  const CsdpSolver csdp;
  EXPECT_GE(TotalBytes(SolverWorkingMemory(csdp, shape)), floor);
}

TEST(SolverWorkingMemory, IsOrderedAsMeasuredSdpaThenCsdpThenSubspace) {
  const auto csdp = std::make_shared<CsdpSolver>();
  const auto sdpa = std::make_shared<SdpaSolver>();
  // The subspace solver's restricted programs keep every variable: its share
  // falls as the blocks grow against them.
  const std::vector<std::pair<double, double>> subspace_share{{600, 0.5}, {1000, 0.25}, {2000, 0.25}};
  for (const auto& [robots, share] : subspace_share) {
    const ProgramShape shape = OperatorLike(robots, robots / 5.0, 6.0 * robots);
    const double with_csdp = TotalBytes(SolverWorkingMemory(*csdp, shape));
    const double with_sdpa = TotalBytes(SolverWorkingMemory(*sdpa, shape));
    const double with_subspace = TotalBytes(SolverWorkingMemory(*Subspace(sdpa), shape));
    EXPECT_GT(with_sdpa, with_csdp) << robots << " robots";
    // The subspace solver holds one dense copy of a large block for its
    // eigenvalue checks, the interior-point solvers more than ten per block.
    EXPECT_GE(with_subspace, 8.0 * robots * robots) << robots << " robots";
    EXPECT_LT(with_subspace, share * with_csdp) << robots << " robots";
  }
}

TEST(SolverWorkingMemory, TheSubspaceSolverPlansItsInnerSolverWhenNoBlockIsLarge) {
  const auto csdp = std::make_shared<CsdpSolver>();
  const ProgramShape shape = OperatorLike(100, 20, 600);  // below min_block (300)
  EXPECT_EQ(TotalBytes(SolverWorkingMemory(*Subspace(csdp), shape)),
            TotalBytes(SolverWorkingMemory(*csdp, shape)));
}

TEST(SolverWorkingMemory, AutoPlansWhatTheSolverItPicksPlans) {
  const auto csdp = std::make_shared<CsdpSolver>();
  const auto sdpa = std::make_shared<SdpaSolver>();
  const auto subspace = Subspace(sdpa);
  const SizeSwitchSolver automatic(
      {{csdp, "csdp", 0}, {sdpa, "sdpa", 14}, {subspace, "subspace", 400}});
  const std::vector<std::pair<double, ConicSolver*>> picks{
      {8, csdp.get()}, {100, sdpa.get()}, {1000, subspace.get()}};
  for (const auto& [robots, picked] : picks) {
    const ProgramShape shape = OperatorLike(robots, robots / 5.0, 6.0 * robots);
    const MemoryPlan plan = SolverWorkingMemory(automatic, shape);
    EXPECT_EQ(TotalBytes(plan), TotalBytes(SolverWorkingMemory(*picked, shape))) << robots;
    ASSERT_FALSE(plan.empty());
    EXPECT_NE(plan.back().what.find("(auto: "), std::string::npos) << plan.back().what;
  }
}

TEST(SolverWorkingMemory, TheShapesLargestBlockIsTheOneAutoSwitchesOn) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    ConvexProgram p(2);
    for (int k = static_cast<int>(rng() % 3); k > 0; --k)
      p.AddLmi(ShiftedBlock(RandomSymmetric(1 + static_cast<int>(rng() % 9), rng), 2, 0));
    for (int k = static_cast<int>(rng() % 3); k > 0; --k) {
      SecondOrderCone cone;
      cone.a = Eigen::MatrixXd::Ones(static_cast<int>(rng() % 8), 2);
      cone.b = Eigen::VectorXd::Zero(cone.a.rows());
      cone.g = Eigen::VectorXd::Zero(2);
      cone.h = 1.0;
      p.AddCone(cone);
    }
    EXPECT_EQ(ShapeOf(p).LargestMatrixBlock(), LargestMatrixBlock(p)) << "trial " << trial;
  }
}

double StatusMiB(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::atof(line.c_str() + key.size()) / 1024.0;
  return -1.0;
}

// max α s.t. L + 11ᵀ/n − α I + Σ tₖ Fₖ ⪰ 0 in two blocks of a random
// network's Laplacian L (Fₖ: link terms), and ‖t‖ ≤ 0.2 in pairs.
ConvexProgram LaplacianProgram(int n, int moves) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> robot(0, n - 1), move(1, moves);
  ConvexProgram p(1 + moves);
  p.objective()(0) = 1.0;
  for (int b = 0; b < 2; ++b) {
    LmiBlock block;
    block.constant = Eigen::MatrixXd::Constant(n, n, 1.0 / n);
    std::vector<std::vector<Eigen::Triplet<double>>> entries(1 + moves);
    for (int i = 0; i < n; ++i) entries[0].emplace_back(i, i, -1.0);
    for (int k = 0; k < 6 * n; ++k) {
      const int i = robot(rng), j = robot(rng), t = move(rng);
      if (i == j) continue;
      const int rows[4] = {i, j, i, j}, cols[4] = {i, j, j, i};
      const double signs[4] = {1.0, 1.0, -1.0, -1.0};
      for (int e = 0; e < 4; ++e) {
        block.constant(rows[e], cols[e]) += signs[e];
        entries[t].emplace_back(rows[e], cols[e], 0.01 * signs[e]);
      }
    }
    block.coefficients.resize(1 + moves);
    for (int t = 0; t <= moves; ++t) {
      block.coefficients[t].resize(n, n);
      block.coefficients[t].setFromTriplets(entries[t].begin(), entries[t].end());
    }
    p.AddLmi(std::move(block));
  }
  for (int q = 0; q + 1 < moves; q += 2) {
    SecondOrderCone cone;
    cone.a = Eigen::MatrixXd::Zero(2, 1 + moves);
    cone.a(0, 1 + q) = cone.a(1, 2 + q) = 1.0;
    cone.b = Eigen::VectorXd::Zero(2);
    cone.g = Eigen::VectorXd::Zero(1 + moves);
    cone.h = 0.2;
    p.AddCone(std::move(cone));
  }
  return p;
}

// The resident memory a solve adds at its peak: the high-water mark reset
// (/proc/self/clear_refs, 5) after the memory freed so far is handed back.
double SolvePeakMiB(ConicSolver& solver, const ConvexProgram& program, SolveStatus* status) {
  malloc_trim(0);
  { std::ofstream("/proc/self/clear_refs") << "5"; }
  const double before = StatusMiB("VmRSS:");
  *status = solver.Solve(program).status;
  return StatusMiB("VmHWM:") - before;
}

TEST(SolverWorkingMemory, PlansAtLeastThePeakASolveAddsAndNotHalfAgainAsMuch) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer's shadow memory is not the solver's";
#endif
  if (StatusMiB("VmHWM:") < 0.0 || !std::ofstream("/proc/self/clear_refs"))
    GTEST_SKIP() << "no /proc/self/status or clear_refs to measure with";
  const ConvexProgram program = LaplacianProgram(240, 20);
  const ProgramShape shape = ShapeOf(program);
  for (const std::shared_ptr<ConicSolver>& solver :
       {std::shared_ptr<ConicSolver>(std::make_shared<CsdpSolver>()),
        std::shared_ptr<ConicSolver>(std::make_shared<SdpaSolver>())}) {
    // Once first, so that what a library sets up once per process (OpenBLAS's
    // buffers, SDPA's) is there whichever test ran before: measured warm,
    // against a plan that counts it, the ratio is at its highest.
    SolveStatus status = solver->Solve(LaplacianProgram(100, 10)).status;
    ASSERT_EQ(status, SolveStatus::kOptimal);
    const double measured = SolvePeakMiB(*solver, program, &status);
    const double planned = TotalBytes(SolverWorkingMemory(*solver, shape)) / kMiB;
    EXPECT_EQ(status, SolveStatus::kOptimal);
    EXPECT_GE(planned, measured) << SolverWorkingMemory(*solver, shape)[0].what;
    EXPECT_LE(planned, 1.5 * measured) << SolverWorkingMemory(*solver, shape)[0].what;
  }
}

}  // namespace
}  // namespace gig
