// Random multi-layer networks for the robot and cost attackers' tests, and an
// independent reference for what remains after an attack: the test's own
// Laplacian of the robots left (from the definition L = D − A) and Eigen's
// own eigen-solver, not gig's.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <vector>

#include "attack_graph.h"

namespace gig::mas::testing {

// A network of 6–30 robots in 2–4 layers. `kind` varies the weights and the
// shape: 0 continuous weights, 1 weights in {1, 2} (many ties), 2 sparse (a
// tree plus few links: removals disconnect it), 3 two clusters joined by one
// robot (a cut vertex).
struct RandomNetwork {
  int n = 0;
  std::vector<Link> links;
  Eigen::VectorXd weights;
  std::vector<int> layer;  // per robot
  Eigen::MatrixXd positions;  // n × 3, for link lengths
};

inline RandomNetwork MakeRandomNetwork(std::mt19937& rng, int kind, int min_n = 6, int max_n = 30) {
  RandomNetwork g;
  g.n = min_n + static_cast<int>(rng() % static_cast<unsigned>(max_n - min_n + 1));
  const int layers = 2 + static_cast<int>(rng() % 3);
  std::uniform_real_distribution<double> u(0.05, 2.0), coord(0.0, 3.0);
  g.positions.resize(g.n, 3);
  for (int r = 0; r < g.n; ++r) {
    g.layer.push_back(r % layers);
    g.positions.row(r) << coord(rng), coord(rng), 1.2 * (r % layers);
  }
  std::vector<double> w;
  auto add = [&](int i, int j) {
    const bool cross = g.layer[i] != g.layer[j];
    g.links.push_back({std::min(i, j), std::max(i, j), cross ? LinkKind::kCrossLayer : LinkKind::kInLayer,
                       false});
    w.push_back(kind == 1 ? 1.0 + static_cast<double>(rng() % 2) : u(rng));
  };
  const double p = kind == 2 ? 0.04 : (g.n > 18 ? 0.25 : 0.45);
  std::bernoulli_distribution coin(p);
  for (int i = 0; i < g.n; ++i)
    for (int j = i + 1; j < g.n; ++j) {
      const bool path = j == i + 1;
      if (kind == 3) {
        // Two clusters, robot 0 the only bridge between them.
        const bool a = i % 2 == 1, b = j % 2 == 1;
        if (i == 0 || (a == b && (path || coin(rng) || (j == i + 2)))) add(i, j);
        continue;
      }
      if (path || coin(rng)) add(i, j);
    }
  g.weights = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  return g;
}

inline AttackGraph GraphOf(const RandomNetwork& g) {
  AttackGraph a;
  a.num_robots = g.n;
  a.links = &g.links;
  a.weights = g.weights;
  for (int r = 0; r < g.n; ++r) a.present.push_back(r);
  a.robot_candidates = a.present;
  for (int k = 0; k < static_cast<int>(g.links.size()); ++k) a.link_candidates.push_back(k);
  return a;
}

// λ₂ of the robots of `a.present` not in `robots`, without the links of
// `cut` and every link of a removed robot: written from the definition.
inline double ReferenceRemaining(const AttackGraph& a, const std::vector<int>& cut,
                                 const std::vector<int>& robots) {
  std::vector<int> keep;
  for (int r : a.present)
    if (std::find(robots.begin(), robots.end(), r) == robots.end()) keep.push_back(r);
  const int m = static_cast<int>(keep.size());
  if (m < 2) return 0.0;
  Eigen::MatrixXd adj = Eigen::MatrixXd::Zero(m, m);
  auto at = [&](int r) {
    const auto it = std::find(keep.begin(), keep.end(), r);
    return it == keep.end() ? -1 : static_cast<int>(it - keep.begin());
  };
  for (int k = 0; k < static_cast<int>(a.links->size()); ++k) {
    if (std::find(cut.begin(), cut.end(), k) != cut.end()) continue;
    const int i = at((*a.links)[k].i), j = at((*a.links)[k].j);
    if (i < 0 || j < 0) continue;
    adj(i, j) += a.weights(k);
    adj(j, i) += a.weights(k);
  }
  const Eigen::MatrixXd lap = Eigen::MatrixXd(adj.rowwise().sum().asDiagonal()) - adj;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(lap, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

}  // namespace gig::mas::testing
