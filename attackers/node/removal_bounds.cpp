#include "removal_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gig::mas {

SearchNode MakeNode(const AttackGraph& g, AttackSet attack) {
  SearchNode node;
  node.attack = std::move(attack);
  node.net = Remaining(g, node.attack);
  node.laplacian = LaplacianOf(node.net);
  if (node.size() >= 2) node.spectrum = SpectrumOnOnesComplement(node.laplacian);
  node.neighbours.assign(static_cast<std::size_t>(node.size()), {});
  for (std::size_t k = 0; k < node.net.links.size(); ++k) {
    const Link& l = node.net.links[k];
    node.neighbours[static_cast<std::size_t>(l.i)].emplace_back(l.j, node.net.weights[k]);
    node.neighbours[static_cast<std::size_t>(l.j)].emplace_back(l.i, node.net.weights[k]);
  }
  return node;
}

Resolvent::Resolvent(const SearchNode& node, double t, bool whole) : node_(node), t_(t) {
  if (node.size() < 2) return;
  const Eigen::VectorXd& mu = node.spectrum.values;
  inverse_gap_ = (mu.array() - t).inverse().matrix();
  if (whole) {
    const Eigen::MatrixXd scaled =
        node.spectrum.vectors * inverse_gap_.cwiseSqrt().asDiagonal();  // n × (n − 1)
    whole_ = scaled * scaled.transpose();
  }
}

Eigen::MatrixXd Resolvent::Block(const std::vector<int>& robots) const {
  const auto s = static_cast<Eigen::Index>(robots.size());
  Eigen::MatrixXd out(s, s);
  if (whole_.size() > 0) {
    for (Eigen::Index a = 0; a < s; ++a)
      for (Eigen::Index b = 0; b < s; ++b) out(a, b) = whole_(robots[a], robots[b]);
    return out;
  }
  // by_robot's column a holds every qᵢ(a): Z_ab = Σᵢ qᵢ(a) qᵢ(b)/(μᵢ − t).
  const Eigen::Index m = inverse_gap_.size();
  Eigen::MatrixXd rows(m, s);
  const Eigen::VectorXd root = inverse_gap_.cwiseSqrt();
  for (Eigen::Index a = 0; a < s; ++a)
    rows.col(a) = root.cwiseProduct(node_.spectrum.by_robot.col(robots[a]));
  out.noalias() = rows.transpose() * rows;
  return out;
}

bool CertainlyAbove(const SearchNode& node, const Resolvent& z, const std::vector<int>& robots,
                    const std::vector<int>& links, double margin, double scale) {
  const int n = node.size();
  const int left = n - static_cast<int>(robots.size());
  // Fewer than two robots left: λ₂ is 0 by convention.
  if (left < 2) return 0.0 > z.t();
  if (!(z.t() < node.lambda2() - margin)) return false;
  // The robots the test involves, and each one's position among them.
  std::vector<int> involved = robots;
  std::vector<double> omega(static_cast<std::size_t>(n), 0.0);
  std::vector<bool> in_r(static_cast<std::size_t>(n), false);
  for (int r : robots) in_r[static_cast<std::size_t>(r)] = true;
  std::vector<int> boundary;  // neighbours of R outside R
  for (int r : robots)
    for (const auto& [u, w] : node.neighbours[static_cast<std::size_t>(r)]) {
      if (in_r[static_cast<std::size_t>(u)] || w <= 0.0) continue;
      if (omega[static_cast<std::size_t>(u)] == 0.0) boundary.push_back(u);
      omega[static_cast<std::size_t>(u)] += w;
    }
  std::sort(boundary.begin(), boundary.end());
  for (int u : boundary) involved.push_back(u);
  for (int k : links) {
    involved.push_back(node.net.links[static_cast<std::size_t>(k)].i);
    involved.push_back(node.net.links[static_cast<std::size_t>(k)].j);
  }
  std::sort(involved.begin(), involved.end());
  involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
  auto pos = [&](int v) {
    return static_cast<Eigen::Index>(std::lower_bound(involved.begin(), involved.end(), v) -
                                     involved.begin());
  };
  const auto s = static_cast<Eigen::Index>(involved.size());
  const auto p = static_cast<Eigen::Index>(boundary.size() + links.size());
  const auto c = static_cast<Eigen::Index>(robots.size());
  if (p == 0) return true;  // nothing but isolated robots removed: λ₂ ≥ μ₁ > t (interlacing)
  // U's columns (in the involved robots' coordinates) and their weights.
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(s, p);
  Eigen::VectorXd weight(p);
  Eigen::Index col = 0;
  for (int v : boundary) {
    u(pos(v), col) = 1.0;
    weight(col++) = scale * omega[static_cast<std::size_t>(v)];
  }
  for (int k : links) {
    const Link& l = node.net.links[static_cast<std::size_t>(k)];
    u(pos(l.i), col) = 1.0;
    u(pos(l.j), col) = -1.0;
    weight(col++) = scale * node.net.weights[static_cast<std::size_t>(k)];
  }
  const Eigen::MatrixXd zb = z.Block(involved);
  const Eigen::MatrixXd zu = zb * u;  // s × p
  Eigen::MatrixXd schur = -(u.transpose() * zu);
  schur.diagonal() += weight.cwiseInverse();
  if (c > 0) {
    Eigen::MatrixXd zrr(c, c), zru(c, p);
    for (Eigen::Index a = 0; a < c; ++a) {
      zru.row(a) = zu.row(pos(robots[static_cast<std::size_t>(a)]));
      for (Eigen::Index b = 0; b < c; ++b)
        zrr(a, b) = zb(pos(robots[static_cast<std::size_t>(a)]), pos(robots[static_cast<std::size_t>(b)]));
    }
    const Eigen::LLT<Eigen::MatrixXd> zrr_factor(zrr);
    if (zrr_factor.info() != Eigen::Success) return false;
    schur += zru.transpose() * zrr_factor.solve(zru);
  }
  if (!schur.allFinite()) return false;
  // Positive definite, with every pivot clear of rounding: a test too close
  // to call is answered "not certain" (the set is then evaluated).
  const Eigen::LLT<Eigen::MatrixXd> factor(schur);
  if (factor.info() != Eigen::Success) return false;
  const double largest = schur.diagonal().cwiseAbs().maxCoeff();
  const Eigen::VectorXd pivots = factor.matrixLLT().diagonal();
  return pivots.cwiseAbs2().minCoeff() > 1e-10 * largest;
}

double RemovalLowerValue(const SearchNode& node, int robot, double scale, double margin,
                         double resolution) {
  constexpr double kNone = -1e300;  // no bound: prunes nothing, stays finite in sums
  if (node.size() - 1 < 2) return kNone;  // λ₂ is 0 by convention there: no term to bound
  double heaviest = 0.0;
  for (const auto& [u, w] : node.neighbours[static_cast<std::size_t>(robot)]) {
    (void)u;
    heaviest = std::max(heaviest, w);
  }
  // Weyl and interlacing: the value is ≥ μ₁ − scale·max ω, where the search starts.
  const double mu1 = node.lambda2();
  double lo = mu1 - scale * heaviest - 2.0 * margin - resolution;
  double hi = mu1 - 2.0 * margin;
  auto above = [&](double t) {
    return CertainlyAbove(node, Resolvent(node, t, false), {robot}, {}, margin, scale);
  };
  if (above(hi)) return hi;
  if (!above(lo)) return kNone;
  while (hi - lo > resolution) {
    const double mid = 0.5 * (lo + hi);
    (above(mid) ? lo : hi) = mid;
  }
  return lo;
}

double RayleighAfter(const SearchNode& node, const std::vector<int>& robots,
                     const std::vector<int>& links) {
  const int n = node.size();
  const int left = n - static_cast<int>(robots.size());
  if (left < 2) return 0.0;
  const Eigen::VectorXd u = node.spectrum.fiedler();
  std::vector<bool> in_r(static_cast<std::size_t>(n), false);
  for (int r : robots) in_r[static_cast<std::size_t>(r)] = true;
  // uᵀLu = μ₁; the links gone with R or F no longer count.
  double energy = node.lambda2(), mass = 1.0, sum = 0.0;
  for (int r : robots) {
    mass -= u(r) * u(r);
    sum += u(r);
    for (const auto& [v, w] : node.neighbours[static_cast<std::size_t>(r)])
      if (!in_r[static_cast<std::size_t>(v)] || v > r) energy -= w * (u(r) - u(v)) * (u(r) - u(v));
  }
  for (int k : links) {
    const Link& l = node.net.links[static_cast<std::size_t>(k)];
    energy -= node.net.weights[static_cast<std::size_t>(k)] * (u(l.i) - u(l.j)) * (u(l.i) - u(l.j));
  }
  // Centring the restriction: Σ over the robots left of u is −Σ_R u.
  mass -= sum * sum / left;
  if (mass <= 1e-12) return std::numeric_limits<double>::infinity();
  return std::max(0.0, energy) / mass;
}

}  // namespace gig::mas
