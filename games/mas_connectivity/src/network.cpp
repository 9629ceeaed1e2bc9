#include "gig/mas/network.h"

#include <cmath>

#include "gig/mas/sparse_spectrum.h"
#include "gig/mas/symmetric_eigen.h"

namespace gig::mas {

Eigen::VectorXd LinkSquaredDistances(const Model& model, const Eigen::MatrixXd& positions) {
  const auto& links = model.links();
  Eigen::VectorXd d(links.size());
  for (size_t k = 0; k < links.size(); ++k)
    d(k) = (positions.row(links[k].i) - positions.row(links[k].j)).squaredNorm();
  return d;
}

Eigen::VectorXd LinkWeights(const Model& model, const Eigen::MatrixXd& positions) {
  Eigen::VectorXd d = LinkSquaredDistances(model, positions);
  for (Eigen::Index k = 0; k < d.size(); ++k) d(k) = model.weight().Value(d(k));
  return d;
}

NetworkOf StateNetwork(const Model& model, const MasState& state) {
  NetworkOf net;
  // A leader's anticipated state carries the weights its program uses.
  net.weights = state.weights_override() ? *state.weights_override()
                                         : LinkWeights(model, state.positions());
  net.removed.assign(model.links().size(), false);
  for (size_t k = 0; k < model.links().size(); ++k) {
    const Link& l = model.links()[k];
    if (state.jammed().count(static_cast<int>(k)) || state.failed().count(l.i) ||
        state.failed().count(l.j)) {
      net.removed[k] = true;
      net.weights(static_cast<Eigen::Index>(k)) = 0.0;
    }
  }
  for (int i = 0; i < model.num_robots(); ++i)
    if (!state.failed().count(i)) net.alive.push_back(i);
  net.is_protected = ProtectedLinks(model, state);
  return net;
}

std::vector<bool> ProtectedLinks(const Model& model, const MasState& state) {
  std::vector<bool> out(model.links().size(), false);
  for (size_t k = 0; k < model.links().size(); ++k)
    out[k] = model.links()[k].is_protected || state.hardened().count(static_cast<int>(k)) > 0;
  return out;
}

Eigen::VectorXd LinkWeights(const Model& model, const MasState& state) {
  return StateNetwork(model, state).weights;
}

double Lambda2(const Model& model, const MasState& state) {
  return Lambda2(model, StateNetwork(model, state));
}

double Lambda2Without(const Model& model, NetworkOf network, const std::vector<int>& cut) {
  for (int k : cut) {
    network.removed[static_cast<std::size_t>(k)] = true;
    network.weights(k) = 0.0;
  }
  return Lambda2(model, network);
}

double Lambda2(const Model& model, const NetworkOf& net) {
  long present = 0;
  for (size_t k = 0; k < model.links().size(); ++k)
    present += !net.removed[k] && net.weights(static_cast<Eigen::Index>(k)) != 0.0;
  const auto alive = static_cast<int>(net.alive.size());
  // Non-finite weights keep the dense solver's NaN rather than a Lanczos error.
  if (UseLanczos(alive, present) && net.weights.allFinite()) {
    if (alive == model.num_robots())
      return LanczosFiedlerSpectrum(alive, model.links(), net.weights, net.removed).lambda2;
    // The network of the robots still there, renumbered.
    std::vector<int> index(model.num_robots(), -1);
    for (int p = 0; p < alive; ++p) index[net.alive[p]] = p;
    std::vector<Link> links;
    std::vector<double> w;
    for (size_t k = 0; k < model.links().size(); ++k) {
      Link l = model.links()[k];
      if (net.removed[k] || index[l.i] < 0 || index[l.j] < 0) continue;
      l.i = index[l.i];
      l.j = index[l.j];
      links.push_back(l);
      w.push_back(net.weights(static_cast<Eigen::Index>(k)));
    }
    return LanczosFiedlerSpectrum(
               alive, links,
               Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size())))
        .lambda2;
  }
  return AlgebraicConnectivity(Laplacian(model.num_robots(), model.links(), net.weights),
                               net.alive);
}

namespace {
Eigen::MatrixXd Restricted(const Eigen::MatrixXd& l, const std::vector<int>& alive) {
  const auto a = static_cast<Eigen::Index>(alive.size());
  Eigen::MatrixXd r(a, a);
  for (Eigen::Index p = 0; p < a; ++p)
    for (Eigen::Index q = 0; q < a; ++q) r(p, q) = l(alive[p], alive[q]);
  return r;
}
}  // namespace

double AlgebraicConnectivity(const Eigen::MatrixXd& laplacian, const std::vector<int>& alive) {
  if (static_cast<Eigen::Index>(alive.size()) == laplacian.rows())
    return AlgebraicConnectivity(laplacian);
  return AlgebraicConnectivity(Restricted(laplacian, alive));
}

Spectrum FiedlerSpectrum(const Eigen::MatrixXd& laplacian, const std::vector<int>& alive) {
  if (static_cast<Eigen::Index>(alive.size()) == laplacian.rows())
    return FiedlerSpectrum(laplacian);
  Spectrum s = FiedlerSpectrum(Restricted(laplacian, alive));
  Eigen::VectorXd full = Eigen::VectorXd::Zero(laplacian.rows());
  for (size_t p = 0; p < alive.size() && s.fiedler.size() > 0; ++p)
    full(alive[p]) = s.fiedler(static_cast<Eigen::Index>(p));
  s.fiedler = full;
  Eigen::MatrixXd space = Eigen::MatrixXd::Zero(laplacian.rows(), s.fiedler_space.cols());
  for (size_t p = 0; p < alive.size(); ++p)
    space.row(alive[p]) = s.fiedler_space.row(static_cast<Eigen::Index>(p));
  s.fiedler_space = space;
  return s;
}

Eigen::MatrixXd Laplacian(int n, const std::vector<Link>& links, const Eigen::VectorXd& weights,
                          const std::vector<bool>& removed) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < links.size(); ++k) {
    if (!removed.empty() && removed[k]) continue;
    const double w = weights(k);
    const int i = links[k].i, j = links[k].j;
    L(i, i) += w;
    L(j, j) += w;
    L(i, j) -= w;
    L(j, i) -= w;
  }
  return L;
}

double AlgebraicConnectivity(const Eigen::MatrixXd& laplacian) {
  if (laplacian.rows() < 2) return 0.0;
  return SymmetricEigenvalues(laplacian)(1);
}

Spectrum FiedlerSpectrum(const Eigen::MatrixXd& laplacian) {
  Spectrum s;
  const auto n = laplacian.rows();
  if (n < 2) return s;
  Eigen::MatrixXd vectors = laplacian;
  Eigen::VectorXd values;
  SymmetricEigenpairs(vectors, values);
  s.lambda2 = values(1);
  s.fiedler = vectors.col(1);
  const double tol = 1e-9 * std::max(1.0, 2.0 * laplacian.diagonal().maxCoeff());
  s.multiplicity = 0;
  for (Eigen::Index k = 1; k < n; ++k)
    if (std::abs(values(k) - s.lambda2) <= tol) ++s.multiplicity;
  s.fiedler_space = vectors.middleCols(1, s.multiplicity);
  return s;
}

}  // namespace gig::mas
