// The small-block method's own form of a program (dense coefficients per
// block, the variables that enter each), how it is made, and the method's
// entry points on it: shared by the method (small_block_ipm.cpp) and the
// subspace solver's rounds, which keep a form and replace some of its blocks
// (small_block_rounds.h).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <vector>

#include "block_form.h"
#include "gig/convex_program.h"
#include "gig/solver.h"
#include "small_block_ipm.h"

namespace gig::sdp {

// A matrix block with the variables that enter it (dense coefficients: the
// blocks are small).
struct SmallBlockMatrix {
  int side = 0;
  Eigen::MatrixXd constant;
  std::vector<int> variables;
  std::vector<Eigen::MatrixXd> coefficients;  // one per entry of `variables`
  // For a block that many variables enter (a restricted block: all of
  // them), the coefficients stacked, [F₁; F₂; …] (side·q × side), so that
  // the Schur complement's products are one BLAS call each; empty otherwise.
  Eigen::MatrixXd stacked;
};

// A diagonal block: entries constant + G z ≥ 0.
struct SmallBlockDiagonal {
  Eigen::VectorXd constant;
  SparseMatrix g;  // entries × variables
};

struct SmallBlockProblem {
  int m = 0;  // variables
  Eigen::VectorXd c;
  std::vector<SmallBlockMatrix> matrices;
  std::vector<SmallBlockDiagonal> diagonals;
  int dimension = 0;  // Σ block sides: the μ of XS = μI averages over it
};

// The method's form of a block form (its variables are the block form's active ones).
SmallBlockProblem SmallBlockFormOf(const BlockForm& form);

// An LMI of the program as SmallBlockFormOf makes it from the block form
// (its coefficients pruned of zeros, those without entries left out); none
// where the block form would put it elsewhere (side 1: a row of the
// diagonal block) or drop it (no variable enters).
std::optional<SmallBlockMatrix> SmallBlockMatrixOf(const LmiBlock& lmi);

// Whether a coefficient has an entry the block form keeps (prune(0, 0):
// every entry that is not zero).
bool EntersBlock(const SparseMatrix& f);

// The method on a form: `to_y` maps its variables to the program's, whose
// objective is `objective`; `dual_offset` is the constant the block form
// took out of the dual bound.
SolveResult SolveSmallBlockForm(const SmallBlockProblem& p,
                                const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& to_y,
                                const Eigen::VectorXd& objective, double dual_offset,
                                const SmallBlockOptions& options);

// A program through its block form, as SolveSmallBlocks does (without the
// BLAS set-up: call it inside OnOneBlasThread).
SolveResult SolveThroughBlockForm(const ConvexProgram& program, const BlockForm& form,
                                  const SmallBlockOptions& options);

// `solve` with one BLAS thread for the small products, under the native
// lock (as the other dense solves: gig/single_threaded_blas.h); its
// `seconds` are the time it took.
SolveResult OnOneBlasThread(const std::function<SolveResult()>& solve);

}  // namespace gig::sdp
