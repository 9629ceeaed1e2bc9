#include "gig/mas/operator_program.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "close_pairs.h"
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

namespace {

// A row Z′ ≥ bound is implied by the move limits when even the largest change
// of the linearised Z′ they allow, 2‖xᵢ − xⱼ‖(dᵢ + dⱼ), leaves this much room:
// the row could never be active, so it is left out (in networks of more than
// kKeepEveryRowUpTo robots, operator_program.h).
constexpr double kImpliedRowMargin = 1.01;

// Whether the pair at squared distance z (planar distance `planar`) with
// minimum distance rho gets a row, when the two may move by `reach_sum`
// together: Z′ ≥ min(ρ², Z), unless the move limits imply it.
bool KeepsDistanceRow(double z, double planar, double rho, double reach_sum,
                      bool drop_implied_rows) {
  const double bound = std::min(rho * rho, z);
  const double largest_change = 2.0 * planar * reach_sum;
  return !drop_implied_rows || z - bound <= kImpliedRowMargin * largest_change;
}

}  // namespace

double CountDistanceRows(const Model& model, const Eigen::MatrixXd& x,
                         const std::vector<int>& controlled, double max_move) {
  const double n = static_cast<double>(x.rows());
  const double m = static_cast<double>(controlled.size());
  if (x.rows() <= kKeepEveryRowUpTo) return m * (m - 1.0) / 2.0 + m * (n - m);
  std::vector<bool> moves(static_cast<size_t>(x.rows()), false);
  for (int r : controlled) moves[r] = true;
  // A kept row's pair is at most this far apart in the plane: with Z > ρ²,
  // D² − ρ² ≤ 1.01 · 2 D · 2 dᵧ solved for the distance D.
  double rho = model.cross_layer_min_distance();
  for (const Layer& layer : model.layers()) rho = std::max(rho, layer.min_distance);
  const double c = kImpliedRowMargin * 2.0 * max_move;
  const double reach = c + std::sqrt(c * c + rho * rho);
  double rows = 0.0;
  ForEachPairNear(x, reach, controlled, [&](int i, int j) {
    const double z = (x.row(i) - x.row(j)).squaredNorm();
    const double planar = (x.row(i) - x.row(j)).head<2>().norm();
    const double reach_sum = max_move * ((moves[i] ? 1.0 : 0.0) + (moves[j] ? 1.0 : 0.0));
    if (KeepsDistanceRow(z, planar, model.MinDistance(i, j), reach_sum, true)) rows += 1.0;
  });
  return rows;
}

OperatorProgramBuilder::OperatorProgramBuilder(const OperatorProblem& pb) {
  const Model& model = *pb.model;
  const int n = model.num_robots();
  const int m = static_cast<int>(pb.controlled.size());
  const Eigen::MatrixXd& x = pb.positions;

  std::vector<int> alive = pb.alive;
  if (alive.empty())
    for (int i = 0; i < n; ++i) alive.push_back(i);
  std::vector<int>& index_in_alive = row_of_robot_;
  index_in_alive.assign(n, -1);
  for (size_t a = 0; a < alive.size(); ++a) index_in_alive[alive[a]] = static_cast<int>(a);
  auto removed = [&](int k) { return !pb.removed_links.empty() && pb.removed_links[k]; };
  const int na = static_cast<int>(alive.size());
  if (na < 2) throw SolverError("the operator's program needs two robots in the network at least");

  EdmReduction edm;
  if (m == 0) {
    out_.basis = Eigen::MatrixXd(0, 0);
  } else if (pb.formulation == Formulation::kPaper) {
    // The EDM of the robots still in the network.
    Eigen::MatrixXd xa(na, 3);
    for (int a = 0; a < na; ++a) xa.row(a) = x.row(alive[a]);
    std::vector<int> controlled_in_alive;
    for (int r : pb.controlled) controlled_in_alive.push_back(index_in_alive[r]);
    edm = ReduceEdm(xa, controlled_in_alive);
    out_.basis = edm.basis;
  } else {
    out_.basis = Eigen::MatrixXd::Identity(2 * m, 2 * m);
  }
  const int p = static_cast<int>(out_.basis.cols());
  moves_ = p;
  // y = [α, t], and a scenario objective's variables after t.
  scenarios_ = static_cast<int>(pb.scenarios.weights.size());
  const bool cvar = scenarios_ > 0 && pb.scenarios.tail < 1.0;
  num_variables_ = 1 + p + std::max(scenarios_ - 1, 0) + (cvar ? 1 + scenarios_ : 0);
  block_size_ = na;
  out_.program = ConvexProgram(num_variables_);
  out_.program.objective()(0) = 1.0;
  if (scenarios_ > 0) SetScenarioObjective(pb.scenarios);

  // ∂δᵢ/∂t (2×p) and the move limit dᵢ of every robot the player moves.
  std::vector<int> controlled_index(n, -1);
  for (int q = 0; q < m; ++q) controlled_index[pb.controlled[q]] = q;
  auto move_of = [&](int i) { return out_.basis.middleRows(2 * controlled_index[i], 2); };
  auto reach = [&](int i) { return controlled_index[i] < 0 ? 0.0 : pb.max_move; };

  // Gradient of Z′ of a pair with respect to t: 2 (xᵢ − xⱼ)ᵀ(∂δᵢ − ∂δⱼ), as
  // its nonzero entries.
  auto distance_gradient = [&](int i, int j) {
    const Eigen::RowVector2d dx = (x.row(i) - x.row(j)).head<2>();
    Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(p);
    if (controlled_index[i] >= 0) g += 2.0 * dx * move_of(i);
    if (controlled_index[j] >= 0) g -= 2.0 * dx * move_of(j);
    return g;
  };

  // Link terms of the network (links of lost robots are removed, network.h),
  // and the bound on α behind γ: α ≤ λ₂(Lᵉ) ≤ tr(Lᵉ)/(n − 1) ≤ 2 Σ|w′|/(n − 1),
  // |w′ − w| ≤ |f′(Z)| · 2‖xᵢ − xⱼ‖ (dᵢ + dⱼ) (docs/model.md).
  const auto& links = model.links();
  link_term_of_.assign(links.size(), -1);
  double sum_abs_weight = 0.0;
  for (size_t k = 0; k < links.size(); ++k) {
    const int i = links[k].i, j = links[k].j;
    if (removed(static_cast<int>(k)) || index_in_alive[i] < 0 || index_in_alive[j] < 0) continue;
    const double z = (x.row(i) - x.row(j)).squaredNorm();
    const double slope = model.weight().Derivative(z);
    LinkTerm term;
    term.a = index_in_alive[i];
    term.b = index_in_alive[j];
    term.weight = model.weight().Value(z);
    if (p > 0 && (controlled_index[i] >= 0 || controlled_index[j] >= 0)) {
      const Eigen::RowVectorXd g = slope * distance_gradient(i, j);
      for (int t = 0; t < p; ++t)
        if (g(t) != 0.0) term.gradient.emplace_back(t, g(t));
    }
    const double planar = (x.row(i) - x.row(j)).head<2>().norm();
    term.bound = std::abs(term.weight) + std::abs(slope) * 2.0 * planar * (reach(i) + reach(j));
    sum_abs_weight += term.bound;
    link_term_of_[k] = static_cast<int>(terms_.size());
    terms_.push_back(std::move(term));
  }
  // Twice the bound plus one: γ·n stays above α even for a move that meets
  // the limits only to the solver's tolerance.
  gamma_ = (2.0 * (2.0 * sum_abs_weight / (na - 1)) + 1.0) / na;

  full_constant_ = Eigen::MatrixXd::Constant(na, na, gamma_);
  std::vector<std::vector<Eigen::Triplet<double>>> entries(p);
  for (const LinkTerm& term : terms_) AddLinkTerm(term, 1.0, full_constant_, entries);
  full_coefficients_.resize(p);
  for (int t = 0; t < p; ++t) {
    full_coefficients_[t].resize(na, na);
    full_coefficients_[t].setFromTriplets(entries[t].begin(), entries[t].end());
  }

  if (p == 0) return;  // frozen: nothing else depends on t

  // Reduced EDM block (small and dense).
  if (pb.formulation == Formulation::kPaper && edm.rank > 0) {
    std::vector<Eigen::MatrixXd> coefficients(num_variables_, Eigen::MatrixXd::Zero(edm.rank, edm.rank));
    for (int t = 0; t < p; ++t) coefficients[1 + t] = edm.lmi_terms[t];
    out_.program.AddLmi(
        LmiBlock::FromDense(Eigen::MatrixXd::Identity(edm.rank, edm.rank), coefficients, "edm"));
  }

  // Minimum distances on the linearised squared distances.
  const bool drop_implied_rows = na > kKeepEveryRowUpTo;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (controlled_index[i] < 0 && controlled_index[j] < 0) continue;
      if (index_in_alive[i] < 0 || index_in_alive[j] < 0) continue;
      const double rho = model.MinDistance(i, j);
      const double z = (x.row(i) - x.row(j)).squaredNorm();
      // Z′ ≥ min(ρ², Z): a pair already too close may not get closer.
      const double bound = std::min(rho * rho, z);
      const double planar = (x.row(i) - x.row(j)).head<2>().norm();
      if (!KeepsDistanceRow(z, planar, rho, reach(i) + reach(j), drop_implied_rows))
        continue;  // implied by the move limits
      const Eigen::RowVectorXd grad = distance_gradient(i, j);
      if (grad.cwiseAbs().maxCoeff() < 1e-14) continue;  // this move cannot change it
      ConvexProgram::Terms row;
      for (int t = 0; t < p; ++t)
        if (grad(t) != 0.0) row.emplace_back(1 + t, -grad(t));
      out_.program.AddInequality(row, z - bound);
    }

  // Move limits ‖δᵢ‖ ≤ dᵧ.
  for (int q = 0; q < m; ++q) {
    const Eigen::MatrixXd dm = out_.basis.middleRows(2 * q, 2);
    if (dm.cwiseAbs().maxCoeff() < 1e-14) continue;
    SecondOrderCone cone;
    cone.a = Eigen::MatrixXd::Zero(2, num_variables_);
    cone.a.middleCols(1, p) = dm;
    cone.b = Eigen::VectorXd::Zero(2);
    cone.g = Eigen::VectorXd::Zero(num_variables_);
    cone.h = pb.max_move;
    cone.label = "move limit";
    out_.program.AddCone(std::move(cone));
  }
}

namespace {

// The other scenarios' variables do not enter a block: zero coefficients of
// its size (the robust program sets every coefficient, and this does nothing).
void SizeUnusedCoefficients(LmiBlock& block) {
  const auto size = block.constant.rows();
  for (SparseMatrix& c : block.coefficients)
    if (c.rows() == 0) c.resize(size, size);
}

}  // namespace

int OperatorProgramBuilder::NextAlpha() const {
  const int s = out_.attack_blocks;
  if (scenarios_ == 0) return 0;
  if (s >= scenarios_)
    throw SolverError("the scenario objective has " + std::to_string(scenarios_) +
                      " weights, and an attack more was added");
  return s == 0 ? 0 : moves_ + s;  // α₀ = y(0); α_s after t
}

void OperatorProgramBuilder::SetScenarioObjective(const ScenarioObjective& objective) {
  const std::vector<double>& w = objective.weights;
  const int n = scenarios_;
  auto alpha = [&](int s) { return s == 0 ? 0 : moves_ + s; };
  Eigen::VectorXd& c = out_.program.objective();
  c.setZero();
  if (objective.tail >= 1.0) {
    for (int s = 0; s < n; ++s) c(alpha(s)) = w[static_cast<std::size_t>(s)];
    return;
  }
  // CVaR_a = max over η of η − (1/a) Σ_s w_s (η − α_s)₊ (Rockafellar and
  // Uryasev): z_s ≥ η − α_s and z_s ≥ 0 are the positive parts.
  const int eta = moves_ + n;
  c(eta) = 1.0;
  for (int s = 0; s < n; ++s) {
    const int z = eta + 1 + s;
    c(z) = -w[static_cast<std::size_t>(s)] / objective.tail;
    out_.program.AddInequality(ConvexProgram::Terms{{eta, 1.0}, {alpha(s), -1.0}, {z, -1.0}}, 0.0);
    out_.program.AddInequality(ConvexProgram::Terms{{z, -1.0}}, 0.0);
  }
}

void OperatorProgramBuilder::AddLinkTerm(
    const LinkTerm& term, double sign, Eigen::MatrixXd& constant,
    std::vector<std::vector<Eigen::Triplet<double>>>& coefficient_entries) {
  // w (eₐ − e_b)(eₐ − e_b)ᵀ: four entries.
  const double w = sign * term.weight;
  constant(term.a, term.a) += w;
  constant(term.b, term.b) += w;
  constant(term.a, term.b) -= w;
  constant(term.b, term.a) -= w;
  for (const auto& [t, g] : term.gradient) {
    auto& entries = coefficient_entries[t];
    const double v = sign * g;
    entries.emplace_back(term.a, term.a, v);
    entries.emplace_back(term.b, term.b, v);
    entries.emplace_back(term.a, term.b, -v);
    entries.emplace_back(term.b, term.a, -v);
  }
}

void OperatorProgramBuilder::AddAttack(const AnticipatedAttack& attack) {
  const std::vector<int>& cut_links = attack.links;
  for (int k : cut_links)
    if (k < 0 || k >= static_cast<int>(link_term_of_.size()))
      throw SolverError("an anticipated attack cuts link " + std::to_string(k) + ", which is no link");
  // Robots the attack removes that are still in the network (one already
  // lost is gone anyway): none, and the block is the link attack's.
  std::vector<bool> gone(static_cast<std::size_t>(block_size_), false);
  bool removes_robots = false;
  for (int r : attack.robots) {
    if (r < 0 || r >= static_cast<int>(row_of_robot_.size()))
      throw SolverError("an anticipated attack removes robot " + std::to_string(r) +
                        ", which is no robot");
    if (row_of_robot_[r] >= 0) gone[static_cast<std::size_t>(row_of_robot_[r])] = removes_robots = true;
  }
  if (removes_robots) {
    std::vector<bool> cut(terms_.size(), false);
    for (int k : cut_links)
      if (link_term_of_[k] >= 0) cut[static_cast<std::size_t>(link_term_of_[k])] = true;
    return AddRobotAttack(cut, gone, NextAlpha());
  }

  const int p = moves_;
  const int alpha = NextAlpha();
  LmiBlock block;
  block.constant = full_constant_;
  // The full terms minus the cut links' (`cut` collects the negated terms).
  std::vector<std::vector<Eigen::Triplet<double>>> cut(p);
  for (int k : cut_links)
    if (link_term_of_[k] >= 0) AddLinkTerm(terms_[link_term_of_[k]], -1.0, block.constant, cut);
  block.coefficients.resize(num_variables_);
  SparseMatrix identity(block_size_, block_size_);
  identity.setIdentity();
  block.coefficients[static_cast<std::size_t>(alpha)] = -identity;
  for (int t = 0; t < p; ++t) {
    if (cut[t].empty()) {
      block.coefficients[1 + t] = full_coefficients_[t];
      continue;
    }
    SparseMatrix taken(block_size_, block_size_);
    taken.setFromTriplets(cut[t].begin(), cut[t].end());
    block.coefficients[1 + t] = full_coefficients_[t] + taken;
    block.coefficients[1 + t].prune(0.0, 0.0);  // entries the cut leaves at exactly 0
  }
  block.label = "attack";
  SizeUnusedCoefficients(block);
  out_.program.AddLmi(std::move(block));
  ++out_.attack_blocks;
}

void OperatorProgramBuilder::AddRobotAttack(const std::vector<bool>& cut,
                                            const std::vector<bool>& gone, int alpha) {
  const int p = moves_;
  // Rows of the robots that remain, renumbered.
  std::vector<int> row(gone.size(), -1);
  int size = 0;
  for (std::size_t a = 0; a < gone.size(); ++a)
    if (!gone[a]) row[a] = size++;
  if (size < 2) {
    // No network is left: λ₂ = 0 by convention (network.h), i.e. α ≤ 0, a
    // row rather than a 1×1 block.
    out_.program.AddInequality(ConvexProgram::Terms{{alpha, 1.0}}, 0.0);
    ++out_.attack_blocks;
    return;
  }
  LmiBlock block;
  block.label = "attack";
  block.coefficients.resize(num_variables_);
  // The links that remain: neither cut nor of a removed robot; γ from their
  // bounds over the robots that remain (docs/model.md, "Anticipating robot
  // attacks": the bound of §2a with n′ robots).
  std::vector<LinkTerm> kept;
  double sum_bound = 0.0;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const LinkTerm& term = terms_[k];
    if (cut[k] || gone[static_cast<std::size_t>(term.a)] || gone[static_cast<std::size_t>(term.b)])
      continue;
    LinkTerm moved = term;
    moved.a = row[static_cast<std::size_t>(term.a)];
    moved.b = row[static_cast<std::size_t>(term.b)];
    sum_bound += term.bound;
    kept.push_back(std::move(moved));
  }
  const double gamma = (2.0 * (2.0 * sum_bound / (size - 1)) + 1.0) / size;
  block.constant = Eigen::MatrixXd::Constant(size, size, gamma);
  std::vector<std::vector<Eigen::Triplet<double>>> entries(p);
  for (const LinkTerm& term : kept) AddLinkTerm(term, 1.0, block.constant, entries);
  SparseMatrix identity(size, size);
  identity.setIdentity();
  block.coefficients[static_cast<std::size_t>(alpha)] = -identity;
  for (int t = 0; t < p; ++t) {
    block.coefficients[1 + t].resize(size, size);
    block.coefficients[1 + t].setFromTriplets(entries[t].begin(), entries[t].end());
  }
  SizeUnusedCoefficients(block);
  out_.program.AddLmi(std::move(block));
  ++out_.attack_blocks;
}

OperatorProgram BuildOperatorProgram(const OperatorProblem& pb) {
  if (!pb.scenarios.weights.empty() && pb.scenarios.weights.size() != pb.attacks.size())
    throw SolverError("a scenario objective needs one weight per attack (" +
                      std::to_string(pb.scenarios.weights.size()) + " weights, " +
                      std::to_string(pb.attacks.size()) + " attacks)");
  OperatorProgramBuilder builder(pb);
  if (pb.attacks.empty()) builder.AddAttack({});
  for (const auto& attack : pb.attacks) builder.AddAttack(attack);
  return builder.built();
}

Eigen::MatrixXd DisplacementFromSolution(const OperatorProgram& built, const Eigen::VectorXd& y) {
  const int p = static_cast<int>(built.basis.cols());
  const int m = static_cast<int>(built.basis.rows()) / 2;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, 3);
  if (p == 0) return d;
  const Eigen::VectorXd delta = built.basis * y.segment(1, p);
  for (int q = 0; q < m; ++q) d.row(q).head<2>() = delta.segment<2>(2 * q).transpose();
  return d;
}

}  // namespace gig::mas
