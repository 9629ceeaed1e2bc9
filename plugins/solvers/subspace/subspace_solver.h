// gig::SubspaceSolver: the solver plugin "subspace", for programs with large
// LMI blocks and few variables (a robot network's eigenvalue program at
// hundreds of robots). Each LMI block of side at least `min_block` is replaced
// by its restriction PᵀF(y)P to a subspace (restricted_program.h), a small
// program solved by the small-block interior-point method (small_block_ipm.h;
// the `inner` solver when that is switched off or does not converge); the lowest eigenvectors of F(y) at that
// solution that F(y) ⪰ 0 violates are added to P, and so on until every block
// holds at y to the tolerance. Each restriction is a relaxation, so its dual
// bound (the inner solver's dual objective, to the inner solver's dual
// feasibility) bounds the program's optimum from above. For an eigenvalue
// program (one variable maximised, entering every block as −s·I:
// feasible_value.h) the variable is then lowered until every block holds, so
// the value returned is a feasible point's, a lower bound on the optimum;
// for any other program y holds the large blocks to the tolerance only, and
// its value is no bound either way (docs/model.md §2b). The start is
// the lowest eigenvectors of F(0), joined by the subspaces the last solve of
// the same program family ended with (basis_memory.h). A cutting-plane
// method with matrix cuts (the spectral bundle method without its proximal
// term; docs/model.md §2b).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "basis_memory.h"
#include "feasible_value.h"
#include "small_block_rounds.h"
#include "sparse_block_check.h"
#include "gig/program_memory.h"
#include "gig/solver.h"

namespace gig {

struct SubspaceOptions {
  int min_block = 300;         // LMI blocks of this side or more are restricted
  int initial_vectors = 4;     // the start: lowest eigenvectors of F(0), per block
  int added_vectors = 12;      // at most this many violated eigenvectors per block and round
  double tolerance = 1e-8;     // λ_min(F(y)) ≥ −tolerance · max(1, max |F0|)
  // An eigenvalue program's blocks also to value_tolerance · s · |t| (not
  // below kValueFloor of the above), so that lowering t to a feasible point
  // costs at most this share of its value (docs/model.md §2b).
  double value_tolerance = 5e-7;
  int max_rounds = 60;         // then the whole program is solved
  double max_fraction = 0.5;   // a basis past this share of its block: the whole program
  bool remember = true;        // start from the last solve's subspaces of the same family
  int remembered_vectors = 48; // at most this many of them per block (the lowest Ritz vectors)
  bool small_blocks = true;    // restricted programs by the small-block method first (small_block_ipm.h)
  int sparse_checks_from = 600; // blocks of this side or more, sparse plus γ11ᵀ: checked by Lanczos and inertia
};

class SubspaceSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  SubspaceSolver(std::shared_ptr<ConicSolver> inner, std::string inner_name, SubspaceOptions options);

  // Safe from several threads when the inner solver is; the only state kept,
  // the remembered subspaces, is behind a mutex.
  SolveResult Solve(const ConvexProgram& program) override;
  // The bases, the eigenvalue checks' dense copy of a large block, and the
  // restricted programs with what the inner solver holds for them; not the
  // inner solver on the whole program, a fallback (subspace_memory.cpp).
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override;

 private:
  // The inner solver on the whole program, saying why.
  using Clock = std::chrono::steady_clock;
  SolveResult SolveByRounds(const ConvexProgram& program, Clock::time_point start);
  // A restricted program: by the small-block method, or the inner solver
  // when that is off or does not reach its tolerances.
  // `blocks` are the restricted large blocks, `restricted` makes the whole
  // restricted program (when the small-block method needs it, or the inner solver).
  SolveResult SolveRestricted(sdp::SmallBlockRounds& rounds, const std::vector<LmiBlock>& blocks,
                              const std::function<ConvexProgram()>& restricted);
  SolveResult SolveWhole(const ConvexProgram& program, const std::string& why, int rounds,
                         int iterations, Clock::time_point start);

  // At the final round's point: lowers the objective's variable of an
  // eigenvalue program (feasible_value.h) until every block holds, so that
  // the value returned is a feasible point's; says what was done.
  std::string MakeFeasible(const ConvexProgram& program, const std::optional<sdp::EigenvalueForm>& form,
                           const std::vector<size_t>& large, std::vector<double> deficit,
                           SolveResult& r) const;

  // The start of each large block: the lowest eigenvectors of F(0), after
  // what the memory holds for the program's family.
  std::vector<Eigen::MatrixXd> StartingBases(const ConvexProgram& program,
                                             const std::vector<size_t>& large,
                                             const std::vector<std::optional<sdp::SparseRankOneBlock>>& splits,
                                             std::uint64_t family) const;
  // What to remember of the final bases at y: the lowest Ritz vectors.
  std::vector<Eigen::MatrixXd> Compressed(const ConvexProgram& program, const std::vector<size_t>& large,
                                          const std::vector<Eigen::MatrixXd>& bases,
                                          const Eigen::VectorXd& y) const;

  std::shared_ptr<ConicSolver> inner_;
  std::string inner_name_;
  SubspaceOptions options_;
  std::unique_ptr<sdp::BasisMemory> memory_;
};

}  // namespace gig
