// How the small-block method's form is made (small_block_method.h).
#include <utility>

#include "small_block_method.h"

namespace gig::sdp {

namespace {

// Blocks that at least this many variables enter form their part of the
// Schur complement from the stacked coefficients.
constexpr size_t kStackedFrom = 8;

void Stack(SmallBlockMatrix& b) {
  if (b.coefficients.size() < kStackedFrom) return;
  const Eigen::Index n = b.side;
  b.stacked.resize(n * static_cast<Eigen::Index>(b.coefficients.size()), n);
  for (size_t t = 0; t < b.coefficients.size(); ++t)
    b.stacked.middleRows(static_cast<Eigen::Index>(t) * n, n) = b.coefficients[t];
}

}  // namespace

SmallBlockProblem SmallBlockFormOf(const BlockForm& form) {
  SmallBlockProblem p;
  p.m = static_cast<int>(form.objective.size());
  p.c = form.objective;
  for (const Block& block : form.blocks) {
    p.dimension += block.size();
    if (block.diagonal) {
      SmallBlockDiagonal d;
      d.constant = block.constant.col(0);
      std::vector<Eigen::Triplet<double>> entries;
      for (int j = 0; j < p.m; ++j)
        for (SparseMatrix::InnerIterator it(block.coefficients[j], 0); it; ++it)
          entries.emplace_back(static_cast<int>(it.row()), j, it.value());
      d.g.resize(block.size(), p.m);
      d.g.setFromTriplets(entries.begin(), entries.end());
      p.diagonals.push_back(std::move(d));
      continue;
    }
    SmallBlockMatrix b;
    b.side = block.size();
    b.constant = block.constant;
    for (int j = 0; j < p.m; ++j) {
      if (block.coefficients[j].nonZeros() == 0) continue;
      b.variables.push_back(j);
      b.coefficients.emplace_back(Eigen::MatrixXd(block.coefficients[j]));
    }
    Stack(b);
    p.matrices.push_back(std::move(b));
  }
  return p;
}

bool EntersBlock(const SparseMatrix& f) {
  for (Eigen::Index k = 0; k < f.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(f, k); it; ++it)
      if (it.value() != 0.0) return true;
  return false;
}

std::optional<SmallBlockMatrix> SmallBlockMatrixOf(const LmiBlock& lmi) {
  SmallBlockMatrix b;
  b.side = static_cast<int>(lmi.constant.rows());
  if (b.side < 2) return std::nullopt;  // a 1 × 1 LMI is a row of the diagonal block
  b.constant = lmi.constant;
  for (size_t j = 0; j < lmi.coefficients.size(); ++j) {
    SparseMatrix f = lmi.coefficients[j];
    f.prune(0.0, 0.0);
    if (f.nonZeros() == 0) continue;
    b.variables.push_back(static_cast<int>(j));
    b.coefficients.emplace_back(Eigen::MatrixXd(f));
  }
  if (b.variables.empty()) return std::nullopt;  // a constant block: checked and dropped
  Stack(b);
  return b;
}

}  // namespace gig::sdp
