// The subspace solver's rounds of restricted programs (small_block_rounds.h).
#include "small_block_rounds.h"

#include <algorithm>
#include <utility>

#include "block_form.h"
#include "small_block_method.h"

namespace gig::sdp {

SmallBlockRounds::SmallBlockRounds(std::vector<size_t> changing, SmallBlockOptions options)
    : changing_(std::move(changing)), options_(options) {}

SmallBlockRounds::~SmallBlockRounds() = default;

SolveResult SmallBlockRounds::Solve(const std::vector<LmiBlock>& blocks,
                                    const std::function<ConvexProgram()>& whole) {
  return OnOneBlasThread([&]() -> SolveResult {
    // A kept form's variables are the program's own (Build), so y is z.
    const auto on_form = [&] {
      return SolveSmallBlockForm(*form_, [](const Eigen::VectorXd& z) { return z; }, form_->c, 0.0, options_);
    };
    if (!built_) {
      built_ = true;
      const ConvexProgram program = whole();
      const BlockForm form = ReduceToBlocks(program);
      Build(program, form);
      return form_ ? on_form() : SolveThroughBlockForm(program, form, options_);
    }
    if (form_ && Update(blocks)) {
      ++updated_rounds_;
      return on_form();
    }
    const ConvexProgram program = whole();
    return SolveThroughBlockForm(program, ReduceToBlocks(program), options_);
  });
}

void SmallBlockRounds::Build(const ConvexProgram& program, const BlockForm& form) {
  const int nv = program.num_variables();
  // In place only where the form's variables are the program's own: no
  // equalities eliminated, none dropped.
  if (form.outcome != BlockForm::Outcome::kSolve || !form.identity || form.free_direction ||
      static_cast<int>(form.active.size()) != nv)
    return;
  auto p = std::make_unique<SmallBlockProblem>(SmallBlockFormOf(form));
  // The matrices are the LMIs of side 2 or more that a variable enters, in
  // the program's order, then the cones.
  const auto& lmis = program.lmis();
  std::vector<int> place(lmis.size(), -1);
  int next = 0;
  for (size_t b = 0; b < lmis.size(); ++b) {
    if (lmis[b].constant.rows() < 2) continue;
    bool entered = false;
    for (const SparseMatrix& f : lmis[b].coefficients) entered = entered || EntersBlock(f);
    if (entered) place[b] = next++;
  }
  positions_.clear();
  int changing_dimension = 0;
  for (size_t b : changing_) {
    if (b >= lmis.size() || place[b] < 0) return;
    const size_t at = static_cast<size_t>(place[b]);
    if (at >= p->matrices.size() || p->matrices[at].side != lmis[b].constant.rows() ||
        p->matrices[at].constant != lmis[b].constant)
      return;  // not where the block form put it: never update in place
    positions_.push_back(at);
    changing_dimension += p->matrices[at].side;
  }
  kept_entries_.assign(static_cast<size_t>(nv), 0);
  for (size_t k = 0; k < p->matrices.size(); ++k) {
    if (std::find(positions_.begin(), positions_.end(), k) != positions_.end()) continue;
    for (int j : p->matrices[k].variables) ++kept_entries_[static_cast<size_t>(j)];
  }
  for (const auto& d : p->diagonals)
    for (int j = 0; j < d.g.outerSize(); ++j)
      if (d.g.col(j).nonZeros() > 0) ++kept_entries_[static_cast<size_t>(j)];
  unchanging_dimension_ = p->dimension - changing_dimension;
  form_ = std::move(p);
}

bool SmallBlockRounds::Update(const std::vector<LmiBlock>& blocks) {
  if (blocks.size() != changing_.size()) return false;
  std::vector<SmallBlockMatrix> made;
  std::vector<bool> entered(kept_entries_.size(), false);
  for (const LmiBlock& lmi : blocks) {
    if (lmi.coefficients.size() != kept_entries_.size()) return false;
    auto b = SmallBlockMatrixOf(lmi);
    if (!b) return false;
    for (int j : b->variables) entered[static_cast<size_t>(j)] = true;
    made.push_back(std::move(*b));
  }
  // A variable that only the changing blocks entered and none enters now
  // would be dropped by the block form.
  for (size_t j = 0; j < entered.size(); ++j)
    if (kept_entries_[j] == 0 && !entered[j]) return false;
  int dimension = unchanging_dimension_;
  for (size_t i = 0; i < made.size(); ++i) {
    dimension += made[i].side;
    form_->matrices[positions_[i]] = std::move(made[i]);
  }
  form_->dimension = dimension;
  return true;
}

}  // namespace gig::sdp
