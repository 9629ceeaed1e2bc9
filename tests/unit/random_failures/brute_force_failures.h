// An independent truth for random failures, written from the definitions
// and not from gig's code: every failure pattern of m items enumerated by a
// bitmask, its probability p^k (1−p)^(m−k), λ₂ of the network that remains
// from an own Laplacian (test_models.h) with the failed links left out or
// the failed robots' rows and columns deleted (a lost robot is gone, not
// isolated; fewer than two robots left: λ₂ = 0), and the risk measures by
// their definitions (F(x) summed outcome by outcome; CVaR by Rockafellar and
// Uryasev's max over t of t − E[(t − X)₊]/α).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "../mas/test_models.h"

namespace gig::mas::testing {

struct Outcome {
  double lambda2 = 0.0;
  double probability = 0.0;
};

// Weights of the model's links at `positions` by the paper's formula
// (MakeCase1Model's and MakeRandomModel's weight: δ = 0.1, c₁ = 2, c₂ = 6).
inline std::vector<double> RefWeights(const Model& model, const Eigen::MatrixXd& positions) {
  const PaperWeight f{0.1, 2.0, 6.0};
  std::vector<double> w;
  for (const Link& l : model.links())
    w.push_back(f.Value((positions.row(l.i) - positions.row(l.j)).squaredNorm()));
  return w;
}

// λ₂ with the links in `cut` gone and the robots in `lost` removed.
inline double RefRemainingLambda2(const Model& model, const std::vector<double>& w,
                                  const std::vector<int>& cut, const std::vector<int>& lost) {
  std::vector<int> index(static_cast<std::size_t>(model.num_robots()), -1);
  int n = 0;
  for (int r = 0; r < model.num_robots(); ++r)
    if (std::find(lost.begin(), lost.end(), r) == lost.end()) index[r] = n++;
  if (n < 2) return 0.0;
  std::vector<std::pair<int, int>> edges;
  std::vector<double> weights;
  for (std::size_t k = 0; k < model.links().size(); ++k) {
    const Link& l = model.links()[k];
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    if (index[l.i] < 0 || index[l.j] < 0) continue;
    edges.emplace_back(index[l.i], index[l.j]);
    weights.push_back(w[k]);
  }
  return RefLambda2(RefLaplacian(n, edges, weights));
}

// Every pattern of `items` (links when `links`, else robots) failing
// independently with probability p, those of probability 0 included.
inline std::vector<Outcome> RefOutcomes(const Model& model, const Eigen::MatrixXd& positions,
                                        const std::vector<int>& items, double p, bool links) {
  const std::vector<double> w = RefWeights(model, positions);
  const int m = static_cast<int>(items.size());
  std::vector<Outcome> out;
  for (long mask = 0; mask < (1L << m); ++mask) {
    std::vector<int> failed;
    double probability = 1.0;
    for (int i = 0; i < m; ++i) {
      const bool fails = (mask >> i) & 1L;
      probability *= fails ? p : 1.0 - p;
      if (fails) failed.push_back(items[static_cast<std::size_t>(i)]);
    }
    const double l2 = links ? RefRemainingLambda2(model, w, failed, {})
                            : RefRemainingLambda2(model, w, {}, failed);
    out.push_back({l2, probability});
  }
  return out;
}

inline double RefExpectation(const std::vector<Outcome>& o) {
  double s = 0.0, total = 0.0;
  for (const Outcome& x : o) s += x.probability * x.lambda2, total += x.probability;
  return s / total;
}

// inf { x : P(X ≤ x) ≥ α }, F summed over all outcomes for each candidate x.
inline double RefQuantile(const std::vector<Outcome>& o, double alpha) {
  double total = 0.0;
  for (const Outcome& x : o) total += x.probability;
  double best = INFINITY;
  for (const Outcome& candidate : o) {
    if (candidate.probability <= 0.0) continue;
    double f = 0.0;
    for (const Outcome& x : o)
      if (x.lambda2 <= candidate.lambda2) f += x.probability;
    if (f >= alpha * total) best = std::min(best, candidate.lambda2);
  }
  return best;
}

// CVaR_α of the low tail: max over t of t − E[(t − X)₊]/α, attained at an
// outcome's value (the objective is concave and piecewise linear in t).
inline double RefLowerCvar(const std::vector<Outcome>& o, double alpha) {
  double total = 0.0;
  for (const Outcome& x : o) total += x.probability;
  double best = -INFINITY;
  for (const Outcome& candidate : o) {
    const double t = candidate.lambda2;
    double shortfall = 0.0;
    for (const Outcome& x : o) shortfall += x.probability / total * std::max(t - x.lambda2, 0.0);
    best = std::max(best, t - shortfall / alpha);
  }
  return best;
}

}  // namespace gig::mas::testing
