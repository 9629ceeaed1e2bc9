#include "subspace_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "gig/error.h"
#include "gig/stopping.h"
#include "feasible_value.h"
#include "lowest_eigenpairs.h"
#include "restricted_program.h"
#include "small_block_rounds.h"
#include "sparse_block_check.h"

namespace gig {

namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// Families remembered at once: one per player of a game is the common case.
constexpr size_t kRememberedFamilies = 16;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Scale(const LmiBlock& block) {
  return std::max(1.0, block.constant.cwiseAbs().maxCoeff());
}

// A large block's check at y: its lowest eigenpairs (the violated ones are
// the cuts) and its deficit, an upper bound on −λ_min when positive.
struct BlockCheck {
  sdp::Eigenpairs lowest;
  double deficit = 0.0;
};

// The densest sparse part a sparse check is tried on (share of n²).
constexpr double kSparseDensity = 0.05;

// An eigenvalue program's tolerance relative to its value is not taken below
// this share of the block's own: for t near 0, a share of |t| would ask for
// more than a check can certify, and relative accuracy means nothing there.
constexpr double kValueFloor = 1e-2;

// The violation each large block may keep at y. `tolerance` of the block's
// scale; for an eigenvalue program at most value_tolerance · s · |t| too,
// because MakeFeasible lowers t by deficit / s: the value returned is then
// within value_tolerance of the restriction's (docs/model.md §2b).
std::vector<double> AllowedDeficits(const SubspaceOptions& options, const std::vector<size_t>& large,
                                    const std::vector<double>& scale,
                                    const std::optional<sdp::EigenvalueForm>& form,
                                    const Eigen::VectorXd& y) {
  std::vector<double> allowed(scale.size(), 0.0);
  for (size_t b : large) {
    const double tol = options.tolerance * scale[b];
    allowed[b] = tol;
    if (!form || !(form->shift_per_unit[b] > 0.0)) continue;
    const double by_value = options.value_tolerance * form->shift_per_unit[b] * std::abs(y(form->variable));
    allowed[b] = std::clamp(by_value, kValueFloor * tol, tol);
  }
  return allowed;
}

// By Lanczos and inertia (sparse_block_check.h); none when undecided. A
// block Lanczos sees no violation in is certified by inertia, at the
// deficit Lanczos suggests or else at the tolerance.
std::optional<BlockCheck> SparseCheck(const sdp::SparseRankOneBlock& split, const LmiBlock& block,
                                      const Eigen::VectorXd& y, int q, double tol, double scale) {
  const SparseMatrix s = sdp::SparsePartAt(split, block, y);
  auto pairs = sdp::LowestSparseEigenpairs(s, split.gamma, q);
  if (!pairs) return std::nullopt;
  BlockCheck check;
  const double lambda = pairs->values(0);
  check.lowest = std::move(*pairs);
  if (lambda < -tol) {
    check.deficit = -lambda;
    return check;
  }
  const double suggested = std::min(tol, std::max(0.0, -lambda) * (1.0 + 1e-6) + 1e-12 * scale);
  for (double d : {suggested, tol}) {
    const auto holds = sdp::HoldsAbove(s, split.gamma, d);
    if (!holds || !*holds) continue;
    check.deficit = d;
    return check;
  }
  return std::nullopt;  // a violation Lanczos missed, or undecided: the dense check
}

BlockCheck DenseCheck(const LmiBlock& block, const Eigen::VectorXd& y, int q) {
  Eigen::MatrixXd m = sdp::BlockAt(block, y);
  BlockCheck check;
  check.lowest = sdp::LowestEigenpairs(m, q);
  check.deficit = std::max(0.0, -check.lowest.values(0));
  return check;
}

}  // namespace

SubspaceSolver::SubspaceSolver(std::shared_ptr<ConicSolver> inner, std::string inner_name,
                               SubspaceOptions options)
    : inner_(std::move(inner)),
      inner_name_(std::move(inner_name)),
      options_(options),
      memory_(std::make_unique<sdp::BasisMemory>(kRememberedFamilies)) {}

std::vector<Eigen::MatrixXd> SubspaceSolver::StartingBases(
    const ConvexProgram& program, const std::vector<size_t>& large,
    const std::vector<std::optional<sdp::SparseRankOneBlock>>& splits, std::uint64_t family) const {
  const auto& lmis = program.lmis();
  std::vector<Eigen::MatrixXd> remembered;
  if (options_.remember) remembered = memory_->Recall(family);
  std::vector<Eigen::MatrixXd> bases(lmis.size());
  for (size_t j = 0; j < large.size(); ++j) {
    const LmiBlock& block = lmis[large[j]];
    // F(0)'s lowest eigenvectors: sparse when the block is split (a start
    // needs no certificate), else dense.
    std::optional<sdp::Eigenpairs> sparse;
    if (splits[large[j]])
      sparse = sdp::LowestSparseEigenpairs(splits[large[j]]->base, splits[large[j]]->gamma,
                                           options_.initial_vectors);
    Eigen::MatrixXd lowest;
    if (sparse) {
      lowest = sparse->vectors;
    } else {
      Eigen::MatrixXd m = block.constant;
      lowest = sdp::LowestEigenpairs(m, options_.initial_vectors).vectors;
    }
    // A block the last solve did not have (a new attack) starts from the
    // subspace of the last block it had: they differ by a cut link or two.
    const Eigen::MatrixXd* before =
        remembered.empty() ? nullptr : &remembered[std::min(j, remembered.size() - 1)];
    if (before && before->rows() == block.constant.rows())
      bases[large[j]] = sdp::ExtendBasis(*before, lowest);
    else
      bases[large[j]] = lowest;
  }
  return bases;
}

std::vector<Eigen::MatrixXd> SubspaceSolver::Compressed(const ConvexProgram& program,
                                                        const std::vector<size_t>& large,
                                                        const std::vector<Eigen::MatrixXd>& bases,
                                                        const Eigen::VectorXd& y) const {
  std::vector<Eigen::MatrixXd> kept;
  for (size_t b : large) {
    const Eigen::MatrixXd& p = bases[b];
    if (p.cols() <= options_.remembered_vectors) {
      kept.push_back(p);
      continue;
    }
    // The Ritz pairs of F(y) on the subspace; the lowest are the directions
    // the solution is tight in.
    Eigen::MatrixXd ritz = p.transpose() * sdp::BlockAt(program.lmis()[b], y) * p;
    ritz = 0.5 * (ritz + ritz.transpose());
    const sdp::Eigenpairs pairs = sdp::LowestEigenpairs(ritz, options_.remembered_vectors);
    kept.push_back(p * pairs.vectors);
  }
  return kept;
}

SolveResult SubspaceSolver::SolveRestricted(sdp::SmallBlockRounds& rounds, const std::vector<LmiBlock>& blocks,
                                            const std::function<ConvexProgram()>& restricted) {
  if (options_.small_blocks) {
    SolveResult r = rounds.Solve(blocks, restricted);
    // Infeasible or unbounded only where the block form decided it.
    if (IsUsable(r.status) || r.status == SolveStatus::kInfeasible ||
        r.status == SolveStatus::kUnbounded)
      return r;
    // Not solved to its tolerances (it decides neither infeasibility nor
    // unboundedness itself): the inner solver decides.
    SolveResult inner = inner_->Solve(restricted());
    inner.iterations += r.iterations;
    inner.solver_message = r.solver_message + "; " + inner_name_ + ": " + inner.solver_message;
    return inner;
  }
  SolveResult r = inner_->Solve(restricted());
  r.solver_message = inner_name_ + ": " + r.solver_message;
  return r;
}

SolveResult SubspaceSolver::SolveWhole(const ConvexProgram& program, const std::string& why,
                                       int rounds, int iterations, Clock::time_point start) {
  SolveResult r = inner_->Solve(program);
  r.iterations += iterations;
  r.seconds = SecondsSince(start);
  r.solver_message = "subspace: the whole program after " + std::to_string(rounds) +
                     " rounds (" + why + "), " + inner_name_ + ": " + r.solver_message;
  return r;
}

std::string SubspaceSolver::MakeFeasible(const ConvexProgram& program,
                                         const std::optional<sdp::EigenvalueForm>& form,
                                         const std::vector<size_t>& large, std::vector<double> deficit,
                                         SolveResult& r) const {
  const auto bound = [&] {
    return "the restriction's dual bound " + Number(r.dual_objective) + " (an upper bound on the optimum)";
  };
  if (!form)
    return "the point holds every large block to the tolerance (not an eigenvalue program: its "
           "value " + Number(r.objective) + " is not lowered to a feasible one), " + bound();
  // The blocks kept whole were solved by the inner solver to its own
  // tolerance only: their deficits count too.
  const auto& lmis = program.lmis();
  for (size_t b = 0; b < lmis.size(); ++b) {
    if (std::find(large.begin(), large.end(), b) != large.end()) continue;
    Eigen::MatrixXd m = sdp::BlockAt(lmis[b], r.y);
    deficit[b] = std::max(0.0, -sdp::LowestEigenpairs(m, 1).values(0));
  }
  const double descent = sdp::DescentForFeasibility(*form, deficit);
  if (!std::isfinite(descent))
    return "a violated block does not depend on the objective's variable (its value is not lowered "
           "to a feasible one), " + bound();
  r.y(form->variable) -= descent;
  r.objective = program.objective().dot(r.y);
  return "value of the point returned " + Number(r.objective) + " (the objective's variable lowered by " +
         Number(descent) + " so that every block holds), " + bound();
}

SolveResult SubspaceSolver::Solve(const ConvexProgram& program) {
  const auto start = Clock::now();
  try {
    return SolveByRounds(program, start);
  } catch (const SolverError& e) {
    // A non-finite solution from the inner solver, or LAPACK failing on it.
    SolveResult r;
    r.status = SolveStatus::kFailed;
    r.seconds = SecondsSince(start);
    r.solver_message = std::string("subspace: ") + e.what();
    return r;
  }
}

SolveResult SubspaceSolver::SolveByRounds(const ConvexProgram& program, Clock::time_point start) {
  const auto& lmis = program.lmis();
  std::vector<size_t> large;
  for (size_t b = 0; b < lmis.size(); ++b)
    if (lmis[b].constant.rows() >= options_.min_block) large.push_back(b);
  if (large.empty()) {
    SolveResult r = inner_->Solve(program);
    r.solver_message = "subspace: no block of side " + std::to_string(options_.min_block) +
                       " or more, " + inner_name_ + ": " + r.solver_message;
    return r;
  }

  // Each block's scale for the tolerance, and the program's family, once.
  std::vector<double> scale(lmis.size(), 1.0);
  for (size_t b : large) scale[b] = Scale(lmis[b]);
  const std::uint64_t family = sdp::FamilyOf(lmis[large.front()]);
  std::vector<std::optional<sdp::SparseRankOneBlock>> splits(lmis.size());
  for (size_t b : large)
    if (lmis[b].constant.rows() >= options_.sparse_checks_from)
      splits[b] = sdp::SplitSparseRankOne(lmis[b], kSparseDensity);
  std::vector<Eigen::MatrixXd> bases = StartingBases(program, large, splits, family);
  const auto form = sdp::FindEigenvalueForm(program);

  int iterations = 0;
  double check_seconds = 0.0;  // the eigenvalue checks, for the message
  int sparse_checks = 0, dense_checks = 0;
  // The restricted programs differ from round to round in the large blocks only.
  sdp::SmallBlockRounds small_blocks(large);
  for (int round = 1; round <= options_.max_rounds; ++round) {
    ThrowIfStopRequested();  // rounds of inner solves: a stop request ends them here
    std::vector<LmiBlock> restricted;
    for (size_t b : large) restricted.push_back(sdp::RestrictedBlock(lmis[b], bases[b], splits[b]));
    SolveResult r = SolveRestricted(small_blocks, restricted,
                                    [&] { return sdp::WithRestrictedBlocks(program, bases, restricted); });
    iterations += r.iterations;
    if (r.status == SolveStatus::kInfeasible) {
      // A relaxation of the program has no feasible point: neither has it.
      r.iterations = iterations;
      r.solver_message = "subspace: the restricted program of round " + std::to_string(round) +
                         " is infeasible, " + r.solver_message;
      return r;
    }
    if (!IsUsable(r.status))
      return SolveWhole(program, std::string("the restricted program ended ") + ToString(r.status),
                        round, iterations, start);

    const auto checks_start = Clock::now();
    double worst = 0.0;  // the largest violation, relative to each block's scale
    bool holds = true;   // every large block within its allowed deficit
    bool too_large = false, grew = false;
    std::vector<double> deficit(lmis.size(), 0.0);  // −λ_min of each large block at y, when > 0
    const std::vector<double> allowed = AllowedDeficits(options_, large, scale, form, r.y);
    for (size_t b : large) {
      const double tol = allowed[b];
      std::optional<BlockCheck> check;
      if (splits[b])
        check = SparseCheck(*splits[b], lmis[b], r.y, options_.added_vectors, tol, scale[b]);
      if (check)
        ++sparse_checks;
      else
        check = DenseCheck(lmis[b], r.y, options_.added_vectors), ++dense_checks;
      const sdp::Eigenpairs& lowest = check->lowest;
      deficit[b] = check->deficit;
      const double violation = std::max(check->deficit, -lowest.values(0));
      worst = std::max(worst, violation / scale[b]);
      holds = holds && violation <= tol;
      int violated = 0;
      while (violated < lowest.values.size() && lowest.values(violated) < -tol) ++violated;
      if (violated == 0) continue;
      const Eigen::Index before = bases[b].cols();
      bases[b] = sdp::ExtendBasis(bases[b], lowest.vectors.leftCols(violated));
      grew = grew || bases[b].cols() > before;
      if (bases[b].cols() > options_.max_fraction * lmis[b].constant.rows()) too_large = true;
    }
    check_seconds += SecondsSince(checks_start);
    if (holds) {
      std::string sizes;
      for (size_t b : large)
        sizes += (sizes.empty() ? "" : ", ") + std::to_string(bases[b].cols()) + "/" +
                 std::to_string(lmis[b].constant.rows());
      if (options_.remember)
        memory_->Remember(family, Compressed(program, large, bases, r.y));
      const std::string value = MakeFeasible(program, form, large, deficit, r);
      r.iterations = iterations;
      r.seconds = SecondsSince(start);
      r.solver_message = "subspace: " + std::to_string(round) + " rounds, bases " + sizes +
                         ", largest LMI violation " + Number(std::max(0.0, worst)) +
                         " (relative), " + value + ", checks " + Number(check_seconds) + " s (" +
                         std::to_string(sparse_checks) + " sparse, " + std::to_string(dense_checks) +
                         " dense), " +
                         r.solver_message;
      return r;
    }
    // Violated directions already in the subspace: the restricted solve is
    // less accurate than the tolerance asks, and more rounds cannot help.
    if (!grew)
      return SolveWhole(program, "the violated directions are in the subspace already", round,
                        iterations, start);
    if (too_large)
      return SolveWhole(program, "a basis grew past " + Number(options_.max_fraction) + " of its block",
                        round, iterations, start);
  }
  return SolveWhole(program, "no convergence in " + std::to_string(options_.max_rounds) + " rounds",
                    options_.max_rounds, iterations, start);
}

}  // namespace gig
