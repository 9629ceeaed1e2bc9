#include "attack_graph.h"

#include "gig/mas/network.h"
#include "gig/mas/sparse_spectrum.h"

namespace gig::mas {

RemainingNetwork Remaining(const AttackGraph& g, const AttackSet& attack) {
  RemainingNetwork r;
  r.local.assign(static_cast<std::size_t>(g.num_robots), -1);
  std::vector<bool> removed(static_cast<std::size_t>(g.num_robots), false);
  for (int v : attack.robots) removed[static_cast<std::size_t>(v)] = true;
  for (int v : g.present)
    if (!removed[static_cast<std::size_t>(v)]) {
      r.local[static_cast<std::size_t>(v)] = static_cast<int>(r.robots.size());
      r.robots.push_back(v);
    }
  std::vector<bool> cut(g.links->size(), false);
  for (int k : attack.links) cut[static_cast<std::size_t>(k)] = true;
  for (std::size_t k = 0; k < g.links->size(); ++k) {
    const double w = g.weights(static_cast<Eigen::Index>(k));
    Link l = (*g.links)[k];
    const int a = r.local[static_cast<std::size_t>(l.i)], b = r.local[static_cast<std::size_t>(l.j)];
    if (cut[k] || w == 0.0 || a < 0 || b < 0) continue;
    l.i = a;
    l.j = b;
    r.links.push_back(l);
    r.weights.push_back(w);
    r.model_link.push_back(static_cast<int>(k));
  }
  return r;
}

Eigen::MatrixXd LaplacianOf(const RemainingNetwork& net) {
  const auto n = static_cast<Eigen::Index>(net.robots.size());
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < net.links.size(); ++k) {
    const double w = net.weights[k];
    const int i = net.links[k].i, j = net.links[k].j;
    l(i, i) += w;
    l(j, j) += w;
    l(i, j) -= w;
    l(j, i) -= w;
  }
  return l;
}

double Lambda2Remaining(const AttackGraph& g, const AttackSet& attack) {
  const RemainingNetwork net = Remaining(g, attack);
  const int n = static_cast<int>(net.robots.size());
  const Eigen::Map<const Eigen::VectorXd> w(net.weights.data(),
                                            static_cast<Eigen::Index>(net.weights.size()));
  if (UseLanczos(n, static_cast<long>(net.links.size())) && w.allFinite())
    return LanczosFiedlerSpectrum(n, net.links, w).lambda2;
  return AlgebraicConnectivity(LaplacianOf(net));
}

}  // namespace gig::mas
