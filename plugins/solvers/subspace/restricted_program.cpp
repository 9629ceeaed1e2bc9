#include "restricted_program.h"

#include <algorithm>
#include <utility>

namespace gig::sdp {

namespace {

// PᵀFP for a sparse symmetric F: only the rows and columns F touches matter,
// so it is P_Rᵀ F_RR P_R over the support R (a few robots' entries for a
// network's link terms) instead of a product with all n rows of P.
SparseMatrix Restrict(const SparseMatrix& f, const Eigen::MatrixXd& p) {
  const int k = static_cast<int>(p.cols());
  SparseMatrix out(k, k);
  if (f.nonZeros() == 0) return out;
  std::vector<int> support;
  std::vector<int> position(f.rows(), -1);
  for (int col = 0; col < f.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(f, col); it; ++it)
      if (it.value() != 0.0 && position[it.row()] < 0) {
        position[it.row()] = static_cast<int>(support.size());
        support.push_back(static_cast<int>(it.row()));
      }
  const int r = static_cast<int>(support.size());
  if (r == 0) return out;
  Eigen::MatrixXd f_rr = Eigen::MatrixXd::Zero(r, r);
  for (int col = 0; col < f.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(f, col); it; ++it)
      if (position[it.col()] >= 0 && position[it.row()] >= 0)
        f_rr(position[it.row()], position[it.col()]) += it.value();
  Eigen::MatrixXd p_r(r, k);
  for (int a = 0; a < r; ++a) p_r.row(a) = p.row(support[a]);
  Eigen::MatrixXd dense = p_r.transpose() * (f_rr * p_r);
  dense = 0.5 * (dense + dense.transpose());  // exactly symmetric, as AddLmi checks
  return dense.sparseView(0.0, 0.0);
}

void CopyRows(const SparseRowMatrix& rows, const Eigen::Map<const Eigen::VectorXd>& rhs,
              bool equality, ConvexProgram& out) {
  for (int row = 0; row < rows.outerSize(); ++row) {
    ConvexProgram::Terms terms;
    for (SparseRowMatrix::InnerIterator it(rows, row); it; ++it)
      terms.emplace_back(static_cast<int>(it.col()), it.value());
    if (equality)
      out.AddEquality(terms, rhs(row));
    else
      out.AddInequality(terms, rhs(row));
  }
}

}  // namespace

LmiBlock RestrictedBlock(const LmiBlock& block, const Eigen::MatrixXd& p,
                         const std::optional<SparseRankOneBlock>& split) {
  LmiBlock restricted;
  restricted.label = block.label + " (restricted to " + std::to_string(p.cols()) + " of " +
                     std::to_string(block.constant.rows()) + ")";
  Eigen::MatrixXd constant;
  if (split) {
    const Eigen::VectorXd ones_p = p.transpose() * Eigen::VectorXd::Ones(p.rows());
    constant = p.transpose() * (split->base * p) + split->gamma * ones_p * ones_p.transpose();
  } else {
    constant = p.transpose() * block.constant * p;
  }
  restricted.constant = 0.5 * (constant + constant.transpose());
  restricted.coefficients.reserve(block.coefficients.size());
  for (const SparseMatrix& f : block.coefficients) restricted.coefficients.push_back(Restrict(f, p));
  return restricted;
}

ConvexProgram RestrictedProgram(const ConvexProgram& program,
                                const std::vector<Eigen::MatrixXd>& bases,
                                const std::vector<std::optional<SparseRankOneBlock>>& splits) {
  std::vector<LmiBlock> restricted;
  for (size_t b = 0; b < program.lmis().size(); ++b)
    if (bases[b].cols() > 0)
      restricted.push_back(RestrictedBlock(program.lmis()[b], bases[b],
                                           b < splits.size() ? splits[b] : std::nullopt));
  return WithRestrictedBlocks(program, bases, std::move(restricted));
}

ConvexProgram WithRestrictedBlocks(const ConvexProgram& program, const std::vector<Eigen::MatrixXd>& bases,
                                   std::vector<LmiBlock> restricted) {
  ConvexProgram out(program.num_variables());
  out.objective() = program.objective();
  size_t next = 0;
  for (size_t b = 0; b < program.lmis().size(); ++b) {
    if (bases[b].cols() == 0)
      out.AddLmi(program.lmis()[b]);
    else
      out.AddLmi(std::move(restricted.at(next++)));
  }
  for (const SecondOrderCone& cone : program.cones()) out.AddCone(cone);
  CopyRows(program.inequality_matrix(), program.inequality_rhs(), false, out);
  CopyRows(program.equality_matrix(), program.equality_rhs(), true, out);
  return out;
}

Eigen::MatrixXd BlockAt(const LmiBlock& block, const Eigen::VectorXd& y) {
  Eigen::MatrixXd m = block.constant;
  for (size_t i = 0; i < block.coefficients.size(); ++i) {
    if (y(static_cast<Eigen::Index>(i)) == 0.0) continue;
    const double yi = y(static_cast<Eigen::Index>(i));
    const SparseMatrix& f = block.coefficients[i];
    for (int col = 0; col < f.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(f, col); it; ++it) m(it.row(), it.col()) += yi * it.value();
  }
  return m;
}

Eigen::MatrixXd ExtendBasis(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& added) {
  Eigen::MatrixXd out(basis.rows(), basis.cols() + added.cols());
  out.leftCols(basis.cols()) = basis;
  Eigen::Index used = basis.cols();
  for (Eigen::Index c = 0; c < added.cols(); ++c) {
    Eigen::VectorXd v = added.col(c);
    const double norm_before = v.norm();
    if (norm_before == 0.0) continue;
    // Twice is enough (Kahan's "twice is enough" for Gram-Schmidt).
    for (int pass = 0; pass < 2; ++pass) v -= out.leftCols(used) * (out.leftCols(used).transpose() * v);
    const double norm = v.norm();
    if (norm < 1e-8 * norm_before) continue;
    out.col(used++) = v / norm;
  }
  out.conservativeResize(Eigen::NoChange, used);
  return out;
}

}  // namespace gig::sdp
