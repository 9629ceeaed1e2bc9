// The reference dense assembly (dense_operator_program.h), as it was.
#include "dense_operator_program.h"

#include <algorithm>

namespace gig::mas::reference {

OperatorProgram BuildDenseOperatorProgram(const OperatorProblem& pb) {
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
  std::vector<AnticipatedAttack> attacks = pb.attacks;
  if (attacks.empty()) attacks.push_back({});
  for (const auto& attack : attacks) {
    std::vector<int> remaining;  // the robots still there after the attack
    for (int r : alive)
      if (std::find(attack.robots.begin(), attack.robots.end(), r) == attack.robots.end())
        remaining.push_back(r);
    if (static_cast<int>(remaining.size()) < na) {
      // Robots removed: Vₑᵀ Lₑ Vₑ − α I with Vₑ a basis of 1⊥ over the robots
      // that remain and Lₑ the Laplacian of the links among them, built anew.
      const int ne = static_cast<int>(remaining.size());
      if (ne < 2) {  // no network left: λ₂ = 0
        out.program.AddInequality(ConvexProgram::Terms{{0, 1.0}}, 0.0);
        ++out.attack_blocks;
        continue;
      }
      const Eigen::MatrixXd ve_small = OrthogonalComplementOfOnes(ne);
      Eigen::MatrixXd ve = Eigen::MatrixXd::Zero(n, ne - 1);
      std::vector<bool> stays(n, false);
      for (int e = 0; e < ne; ++e) {
        ve.row(remaining[e]) = ve_small.row(e);
        stays[remaining[e]] = true;
      }
      Eigen::MatrixXd constant = Eigen::MatrixXd::Zero(ne - 1, ne - 1);
      std::vector<Eigen::MatrixXd> coefficients(nv, Eigen::MatrixXd::Zero(ne - 1, ne - 1));
      coefficients[0] = -Eigen::MatrixXd::Identity(ne - 1, ne - 1);
      for (int k = 0; k < nl; ++k) {
        if (removed(k) || !stays[links[k].i] || !stays[links[k].j]) continue;
        if (std::find(attack.links.begin(), attack.links.end(), k) != attack.links.end()) continue;
        const Eigen::VectorXd b = ve.row(links[k].i) - ve.row(links[k].j);
        const Eigen::MatrixXd outer = b * b.transpose();
        constant += weight(k) * outer;
        for (int t = 0; t < p; ++t) coefficients[1 + t] += weight_gradient[k](t) * outer;
      }
      out.program.AddLmi(LmiBlock::FromDense(std::move(constant), coefficients, "attack"));
      ++out.attack_blocks;
      continue;
    }
    Eigen::MatrixXd constant = full_constant;
    std::vector<Eigen::MatrixXd> coefficients(nv);
    coefficients[0] = -Eigen::MatrixXd::Identity(na - 1, na - 1);
    for (int t = 0; t < p; ++t) coefficients[1 + t] = full_terms[t];
    for (int k : attack.links) {
      constant -= weight(k) * link_outer[k];
      for (int t = 0; t < p; ++t) coefficients[1 + t] -= weight_gradient[k](t) * link_outer[k];
    }
    out.program.AddLmi(LmiBlock::FromDense(std::move(constant), coefficients, "attack"));
    ++out.attack_blocks;
  }

  if (p == 0) return out;  // frozen: nothing else depends on t

  // Reduced EDM block.
  if (pb.formulation == Formulation::kPaper && edm.rank > 0) {
    std::vector<Eigen::MatrixXd> coefficients(nv, Eigen::MatrixXd::Zero(edm.rank, edm.rank));
    for (int t = 0; t < p; ++t) coefficients[1 + t] = edm.lmi_terms[t];
    out.program.AddLmi(
        LmiBlock::FromDense(Eigen::MatrixXd::Identity(edm.rank, edm.rank), coefficients, "edm"));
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

}  // namespace gig::mas::reference
