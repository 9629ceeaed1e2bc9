#include "feasible_value.h"

#include <cmath>
#include <limits>

namespace gig::sdp {

namespace {

// s when `f` is −s·I (s ≥ 0, a zero matrix included), else none.
std::optional<double> NegativeIdentityScale(const SparseMatrix& f) {
  const Eigen::Index n = f.rows();
  if (f.nonZeros() == 0) return 0.0;
  std::optional<double> s;
  for (Eigen::Index col = 0; col < f.outerSize(); ++col) {
    int on_diagonal = 0;
    for (SparseMatrix::InnerIterator it(f, col); it; ++it) {
      if (it.value() == 0.0) continue;
      if (it.row() != it.col()) return std::nullopt;
      if (s && -it.value() != *s) return std::nullopt;
      s = -it.value();
      ++on_diagonal;
    }
    if (on_diagonal == 0) return std::nullopt;  // a zero on the diagonal of a nonzero matrix
  }
  if (!s || *s < 0.0 || n == 0) return std::nullopt;
  return s;
}

}  // namespace

std::optional<EigenvalueForm> FindEigenvalueForm(const ConvexProgram& program) {
  const Eigen::VectorXd& c = program.objective();
  int t = -1;
  for (Eigen::Index i = 0; i < c.size(); ++i)
    if (c(i) != 0.0) {
      if (t >= 0 || c(i) < 0.0) return std::nullopt;
      t = static_cast<int>(i);
    }
  if (t < 0) return std::nullopt;
  EigenvalueForm form;
  form.variable = t;
  for (const LmiBlock& block : program.lmis()) {
    const auto s = NegativeIdentityScale(block.coefficients[t]);
    if (!s) return std::nullopt;
    form.shift_per_unit.push_back(*s);
  }
  for (const SecondOrderCone& cone : program.cones())
    if (cone.a.col(t).cwiseAbs().maxCoeff() != 0.0 || cone.g(t) > 0.0) return std::nullopt;
  const SparseRowMatrix e = program.equality_matrix();
  for (Eigen::Index row = 0; row < e.outerSize(); ++row)
    for (SparseRowMatrix::InnerIterator it(e, row); it; ++it)
      if (it.col() == t && it.value() != 0.0) return std::nullopt;
  const SparseRowMatrix g = program.inequality_matrix();
  for (Eigen::Index row = 0; row < g.outerSize(); ++row)
    for (SparseRowMatrix::InnerIterator it(g, row); it; ++it)
      if (it.col() == t && it.value() < 0.0) return std::nullopt;
  return form;
}

double DescentForFeasibility(const EigenvalueForm& form, const std::vector<double>& deficit) {
  double descent = 0.0;
  for (std::size_t b = 0; b < deficit.size(); ++b) {
    if (!(deficit[b] > 0.0)) continue;
    if (!(form.shift_per_unit[b] > 0.0)) return std::numeric_limits<double>::infinity();
    descent = std::max(descent, deficit[b] / form.shift_per_unit[b]);
  }
  return descent;
}

}  // namespace gig::sdp
