#include "gig/mas/operator_program.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "gig/error.h"
#include "gig/mas/network.h"

namespace gig::mas {

namespace {

// Centering matrix applied to rows: C·M.
Eigen::MatrixXd Centred(const Eigen::MatrixXd& m) {
  return m.rowwise() - m.colwise().mean();
}

// Null space of a matrix, orthonormal columns, rank decided relative to the
// largest singular value.
Eigen::MatrixXd NullSpace(const Eigen::MatrixXd& a, int cols) {
  if (a.rows() == 0) return Eigen::MatrixXd::Identity(cols, cols);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double tol = 1e-9 * std::max(1.0, s.size() ? s(0) : 0.0);
  int rank = 0;
  for (Eigen::Index k = 0; k < s.size(); ++k)
    if (s(k) > tol) ++rank;
  return svd.matrixV().rightCols(cols - rank);
}

}  // namespace

Eigen::MatrixXd OrthogonalComplementOfOnes(int n) {
  Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(n, 1);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(ones);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  return q.rightCols(n - 1);
}

Eigen::MatrixXd EdmMatrix(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& displacement) {
  const int n = static_cast<int>(positions.rows());
  Eigen::MatrixXd z(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::RowVector3d dx = positions.row(i) - positions.row(j);
      const Eigen::RowVector3d dd = displacement.row(i) - displacement.row(j);
      z(i, j) = dx.squaredNorm() + 2.0 * dd.dot(dx);
    }
  Eigen::MatrixXd c = Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / n);
  return -c * z * c;
}

EdmReduction ReduceEdm(const Eigen::MatrixXd& positions, const std::vector<int>& controlled) {
  const int n = static_cast<int>(positions.rows());
  const int m = static_cast<int>(controlled.size());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Centred(positions), Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  int r = 0;
  for (Eigen::Index k = 0; k < sv.size(); ++k)
    if (sv(k) > 1e-9 * std::max(1.0, sv(0))) ++r;
  const Eigen::MatrixXd u = svd.matrixU().leftCols(r);
  const Eigen::MatrixXd w = svd.matrixV().leftCols(r);
  const Eigen::VectorXd s_inv = sv.head(r).cwiseInverse();

  // Column q of `off_range` is vec((I − UUᵀ) C Δ_q W) for the unit move Δ_q of
  // robot controlled[q/2] along axis q%2; `in_range` is Uᵀ C Δ_q W.
  Eigen::MatrixXd off_range(n * r, 2 * m);
  std::vector<Eigen::MatrixXd> in_range(2 * m);
  for (int q = 0; q < 2 * m; ++q) {
    Eigen::VectorXd ce = -Eigen::VectorXd::Constant(n, 1.0 / n);
    ce(controlled[q / 2]) += 1.0;
    const Eigen::RowVectorXd w_row = w.row(q % 2);
    const Eigen::MatrixXd cdw = ce * w_row;  // n×r
    in_range[q] = u.transpose() * cdw;
    const Eigen::MatrixXd off = cdw - u * in_range[q];
    off_range.col(q) = Eigen::Map<const Eigen::VectorXd>(off.data(), n * r);
  }
  EdmReduction red;
  red.rank = r;
  red.basis = NullSpace(off_range, 2 * m);
  for (int k = 0; k < red.basis.cols(); ++k) {
    Eigen::MatrixXd kmat = Eigen::MatrixXd::Zero(r, r);
    for (int q = 0; q < 2 * m; ++q) kmat += red.basis(q, k) * in_range[q];
    const Eigen::MatrixXd sk = s_inv.asDiagonal() * kmat;
    red.lmi_terms.push_back(sk + sk.transpose());
  }
  return red;
}

Eigen::VectorXd LinearisedWeights(const Model& model, const Eigen::MatrixXd& positions,
                                  const Eigen::MatrixXd& full_displacement) {
  const auto& links = model.links();
  Eigen::VectorXd w(links.size());
  for (size_t k = 0; k < links.size(); ++k) {
    const Eigen::RowVector3d dx = positions.row(links[k].i) - positions.row(links[k].j);
    const Eigen::RowVector3d dd =
        full_displacement.row(links[k].i) - full_displacement.row(links[k].j);
    const double z = dx.squaredNorm();
    w(k) = model.weight().Value(z) + model.weight().Derivative(z) * 2.0 * dd.dot(dx);
  }
  return w;
}

OperatorProgram BuildOperatorProgram(const OperatorProblem& pb) {
  const Model& model = *pb.model;
  const int n = model.num_robots();
  const int m = static_cast<int>(pb.controlled.size());
  const Eigen::MatrixXd& x = pb.positions;

  std::vector<int> alive = pb.alive;
  if (alive.empty())
    for (int i = 0; i < n; ++i) alive.push_back(i);
  std::vector<bool> is_alive(n, false);
  for (int r : alive) is_alive[r] = true;
  auto removed = [&](int k) { return !pb.removed_links.empty() && pb.removed_links[k]; };

  OperatorProgram out;
  EdmReduction edm;
  if (m == 0) {
    out.basis = Eigen::MatrixXd(0, 0);
  } else if (pb.formulation == Formulation::kPaper) {
    // The EDM of the robots still in the network.
    std::vector<int> index_in_alive(n, -1);
    Eigen::MatrixXd xa(static_cast<Eigen::Index>(alive.size()), 3);
    for (size_t a = 0; a < alive.size(); ++a) {
      index_in_alive[alive[a]] = static_cast<int>(a);
      xa.row(static_cast<Eigen::Index>(a)) = x.row(alive[a]);
    }
    std::vector<int> controlled_in_alive;
    for (int r : pb.controlled) controlled_in_alive.push_back(index_in_alive[r]);
    edm = ReduceEdm(xa, controlled_in_alive);
    out.basis = edm.basis;
  } else {
    out.basis = Eigen::MatrixXd::Identity(2 * m, 2 * m);
  }
  const int p = static_cast<int>(out.basis.cols());
  const int nv = 1 + p;  // y = [α, t]
  out.program = ConvexProgram(nv);
  out.program.objective()(0) = 1.0;

  // ∂δᵢ/∂t for every robot (2×p; zero for robots the player does not move).
  std::vector<Eigen::MatrixXd> move_of(n, Eigen::MatrixXd::Zero(2, p));
  for (int q = 0; q < m; ++q) move_of[pb.controlled[q]] = out.basis.middleRows(2 * q, 2);

  // Gradient of Z′ of a pair with respect to t: 2 (xᵢ − xⱼ)ᵀ(∂δᵢ − ∂δⱼ).
  auto distance_gradient = [&](int i, int j) -> Eigen::RowVectorXd {
    const Eigen::RowVector2d dx = (x.row(i) - x.row(j)).head<2>();
    return 2.0 * dx * (move_of[i] - move_of[j]);
  };

  // Attack LMIs: Vᵀ L(δ) V − α I, built once for all links and then, per
  // attack, with the cut links' contributions subtracted.
  // V: orthonormal basis of 1⊥ over the robots still there (rows of lost
  // robots are 0).
  const int na = static_cast<int>(alive.size());
  const Eigen::MatrixXd va = OrthogonalComplementOfOnes(na);
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(n, na - 1);
  for (int a = 0; a < na; ++a) v.row(alive[a]) = va.row(a);
  const auto& links = model.links();
  const int nl = static_cast<int>(links.size());
  std::vector<Eigen::MatrixXd> link_outer(nl, Eigen::MatrixXd::Zero(na - 1, na - 1));
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nl);
  std::vector<Eigen::RowVectorXd> weight_gradient(nl, Eigen::RowVectorXd::Zero(p));
  Eigen::MatrixXd full_constant = Eigen::MatrixXd::Zero(na - 1, na - 1);
  std::vector<Eigen::MatrixXd> full_terms(p, Eigen::MatrixXd::Zero(na - 1, na - 1));
  for (int k = 0; k < nl; ++k) {
    if (removed(k)) continue;
    const Eigen::VectorXd b = v.row(links[k].i) - v.row(links[k].j);
    link_outer[k] = b * b.transpose();
    const double z = (x.row(links[k].i) - x.row(links[k].j)).squaredNorm();
    weight(k) = model.weight().Value(z);
    weight_gradient[k] = model.weight().Derivative(z) * distance_gradient(links[k].i, links[k].j);
    full_constant += weight(k) * link_outer[k];
    for (int t = 0; t < p; ++t) full_terms[t] += weight_gradient[k](t) * link_outer[k];
  }
  std::vector<std::vector<int>> attacks = pb.attacks;
  if (attacks.empty()) attacks.push_back({});
  for (const auto& attack : attacks) {
    LmiBlock block;
    block.constant = full_constant;
    block.coefficients.assign(nv, Eigen::MatrixXd());
    block.coefficients[0] = -Eigen::MatrixXd::Identity(na - 1, na - 1);
    for (int t = 0; t < p; ++t) block.coefficients[1 + t] = full_terms[t];
    for (int k : attack) {
      block.constant -= weight(k) * link_outer[k];
      for (int t = 0; t < p; ++t) block.coefficients[1 + t] -= weight_gradient[k](t) * link_outer[k];
    }
    block.label = "attack";
    out.program.AddLmi(std::move(block));
    ++out.attack_blocks;
  }

  if (p == 0) return out;  // frozen: nothing else depends on t

  // Reduced EDM block.
  if (pb.formulation == Formulation::kPaper && edm.rank > 0) {
    LmiBlock block;
    block.constant = Eigen::MatrixXd::Identity(edm.rank, edm.rank);
    block.coefficients.assign(nv, Eigen::MatrixXd::Zero(edm.rank, edm.rank));
    for (int t = 0; t < p; ++t) block.coefficients[1 + t] = edm.lmi_terms[t];
    block.label = "edm";
    out.program.AddLmi(std::move(block));
  }

  // Minimum distances on the linearised squared distances.
  std::vector<bool> is_controlled(n, false);
  for (int r : pb.controlled) is_controlled[r] = true;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!is_controlled[i] && !is_controlled[j]) continue;
      if (!is_alive[i] || !is_alive[j]) continue;
      const Eigen::RowVectorXd grad = distance_gradient(i, j);
      if (grad.cwiseAbs().maxCoeff() < 1e-14) continue;  // this move cannot change it
      const double rho = model.MinDistance(i, j);
      const double z = (x.row(i) - x.row(j)).squaredNorm();
      // Z′ ≥ min(ρ², Z): a pair already too close may not get closer.
      const double bound = std::min(rho * rho, z);
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(nv);
      row.tail(p) = -grad;
      out.program.AddInequality(row, z - bound);
    }

  // Move limits ‖δᵢ‖ ≤ dᵧ.
  for (int q = 0; q < m; ++q) {
    const Eigen::MatrixXd& dm = move_of[pb.controlled[q]];
    if (dm.cwiseAbs().maxCoeff() < 1e-14) continue;
    SecondOrderCone cone;
    cone.a = Eigen::MatrixXd::Zero(2, nv);
    cone.a.rightCols(p) = dm;
    cone.b = Eigen::VectorXd::Zero(2);
    cone.g = Eigen::VectorXd::Zero(nv);
    cone.h = pb.max_move;
    cone.label = "move limit";
    out.program.AddCone(std::move(cone));
  }
  return out;
}

Eigen::MatrixXd DisplacementFromSolution(const OperatorProgram& built, const Eigen::VectorXd& y) {
  const int p = static_cast<int>(built.basis.cols());
  const int m = static_cast<int>(built.basis.rows()) / 2;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, 3);
  if (p == 0) return d;
  const Eigen::VectorXd delta = built.basis * y.tail(p);
  for (int q = 0; q < m; ++q) d.row(q).head<2>() = delta.segment<2>(2 * q).transpose();
  return d;
}

}  // namespace gig::mas
