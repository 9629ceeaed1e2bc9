// gig::sdp::SmallBlockRounds: the small-block method (small_block_ipm.h) on
// the subspace solver's rounds of restricted programs, keeping the method's
// form of the program from one round to the next.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "gig/convex_program.h"
#include "gig/solver.h"
#include "small_block_ipm.h"

namespace gig::sdp {

struct BlockForm;          // block_form.h
struct SmallBlockProblem;  // the method's own form of a program (small_block_method.h)

// The rounds of the subspace solver: programs that differ only in some LMI
// blocks (the restrictions, which change every round), everything else (the
// cones, the linear rows, the small blocks) the same. The method's form of a
// program is built from its block form (ReduceToBlocks), which at hundreds of
// variables and cones costs more than the solve; here it is built once, at
// the first round, and each later round replaces only the changing blocks.
// The form is the very one SolveSmallBlocks builds from the whole program,
// block for block and entry for entry, so each result is the same bit for
// bit. Where an update in place could differ (equalities, a variable that
// the blocks kept do not enter, a changing block of side 1 or that no
// variable enters: what the block form eliminates or moves), the round's
// whole program is solved by SolveSmallBlocks instead.
class SmallBlockRounds {
 public:
  // `changing`: the indices of the program's LMI blocks that change.
  SmallBlockRounds(std::vector<size_t> changing, SmallBlockOptions options = {});
  ~SmallBlockRounds();
  SmallBlockRounds(const SmallBlockRounds&) = delete;
  SmallBlockRounds& operator=(const SmallBlockRounds&) = delete;

  // The round whose changing blocks are `blocks` (in the order of
  // `changing`); `whole` makes the round's whole program, called only when
  // the form is built (the first round) or cannot be updated in place.
  SolveResult Solve(const std::vector<LmiBlock>& blocks, const std::function<ConvexProgram()>& whole);

  // Rounds solved by updating the form in place (the others: from the whole program).
  int updated_rounds() const { return updated_rounds_; }

 private:
  // The form from the first round's block form; none (form_ null) where
  // it cannot be updated in place.
  void Build(const ConvexProgram& program, const BlockForm& form);
  // The changing blocks replaced; false where that is not the block form's.
  bool Update(const std::vector<LmiBlock>& blocks);

  std::vector<size_t> changing_;
  SmallBlockOptions options_;
  bool built_ = false;
  std::unique_ptr<SmallBlockProblem> form_;  // null once built: not updatable
  std::vector<size_t> positions_;            // each changing block's place among the form's matrices
  std::vector<int> kept_entries_;            // per variable: how many unchanging blocks it enters
  int unchanging_dimension_ = 0;             // Σ sides of the unchanging blocks
  int updated_rounds_ = 0;
};

}  // namespace gig::sdp
