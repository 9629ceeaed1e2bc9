#include "block_form_memory.h"

#include <algorithm>
#include <cstdio>

namespace gig::sdp {

namespace {

// An Eigen::SparseMatrix object with its column index allocated (what an
// empty coefficient costs besides 4 bytes per column), and an entry (value
// and row index).
constexpr double kSparseMatrixBytes = 96.0;
constexpr double kSparseEntryBytes = 12.0;

}  // namespace

double BlockFormShape::DenseEntries() const {
  double entries = 0.0;
  for (const LmiShape& block : matrices) entries += block.count * block.side * block.side;
  return entries;
}

double BlockFormShape::BlockCount() const {
  double count = diagonal > 0.0 ? 1.0 : 0.0;
  for (const LmiShape& block : matrices) count += block.count;
  return count;
}

double BlockFormShape::LargestSide() const {
  double side = 0.0;
  for (const LmiShape& block : matrices) side = std::max(side, block.side);
  return side;
}

std::string CountText(double x) {
  char out[32];
  std::snprintf(out, sizeof out, x < 1e7 ? "%.0f" : "%.3g", x);
  return out;
}

std::string BlockFormShape::Describe() const {
  const double side = LargestSide();
  double largest = 0.0, others = 0.0;
  for (const LmiShape& block : matrices) (block.side == side ? largest : others) += block.count;
  std::string text = CountText(largest) + (largest == 1.0 ? " block of " : " blocks of ") +
                     CountText(side) + "×" + CountText(side);
  if (others > 0.0) text += " and " + CountText(others) + " smaller";
  if (diagonal > 0.0) text += ", " + CountText(diagonal) + " diagonal entries";
  return text;
}

BlockFormShape BlockFormOf(const ProgramShape& shape) {
  // As ReduceToBlocks builds it: equalities eliminated (each removes a
  // variable), LMIs of side 1 and the rows of G into the diagonal block,
  // each cone an arrow block of side rows + 1.
  BlockFormShape form;
  form.variables = std::max(shape.variables - shape.equalities, 0.0);
  form.equalities = shape.equalities;
  for (const LmiShape& lmi : shape.lmis) {
    if (lmi.count <= 0.0) continue;
    if (lmi.side < 2.0)
      form.diagonal += lmi.count * lmi.side;
    else
      form.matrices.push_back(lmi);
    form.nonzeros += lmi.count * lmi.nonzeros;
  }
  for (const ConeShape& cone : shape.cones) {
    if (cone.count <= 0.0) continue;
    if (cone.rows <= 0.0) {
      form.diagonal += cone.count;
      continue;
    }
    // The arrow [[t I, u], [uᵀ, t]]: each of A's entries twice, g's on the diagonal.
    const double side = cone.rows + 1.0;
    const double nonzeros = 2.0 * cone.nonzeros + side * cone.g_nonzeros;
    form.matrices.push_back({side, nonzeros, cone.count});
    form.nonzeros += cone.count * nonzeros;
  }
  form.diagonal += shape.inequalities;
  form.nonzeros += shape.inequality_nonzeros;
  return form;
}

double BlockFormBytes(const BlockFormShape& form) {
  double bytes = 8.0 * form.DenseEntries() + kSparseEntryBytes * form.nonzeros;
  for (const LmiShape& block : form.matrices)
    bytes += block.count * form.variables * (kSparseMatrixBytes + 4.0 * (block.side + 1.0));
  if (form.diagonal > 0.0) bytes += 8.0 * form.diagonal + form.variables * kSparseMatrixBytes;
  // y = y0 + N z: N dense over the program's variables.
  if (form.equalities > 0.0) bytes += 8.0 * (form.variables + form.equalities) * form.variables;
  return bytes;
}

MemoryPlan InteriorPointMemory(const std::string& solver, const InteriorPointCosts& costs,
                               const ProgramShape& shape) {
  const BlockFormShape form = BlockFormOf(shape);
  if (form.BlockCount() == 0.0) return {};
  const double v = form.variables;
  const double largest = form.LargestSide();
  const double bytes = costs.fixed_bytes + BlockFormBytes(form) +
                       8.0 * costs.dense_copies * form.DenseEntries() +
                       8.0 * costs.largest_block_copies * largest * largest +
                       8.0 * costs.diagonal_copies * form.diagonal +
                       8.0 * costs.schur_copies * v * v + costs.bytes_per_nonzero * form.nonzeros +
                       costs.bytes_per_block_variable * form.BlockCount() * v;
  return {{bytes,
           "for " + solver + "'s working copies of " + form.Describe() + " over " + CountText(v) +
               " variables",
           /*transient=*/true}};
}

}  // namespace gig::sdp
