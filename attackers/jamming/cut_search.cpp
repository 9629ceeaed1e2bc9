#include "cut_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <queue>
#include <utility>

#include "gig/debug_check.h"
#include "gig/error.h"
#include "gig/mas/network.h"
#include "gig/stopping.h"
#include "cut_resolvent.h"
#include "disconnecting_cut.h"
#include "single_link_resolvent.h"
#include "gig/mas/sparse_spectrum.h"
#include "spectral_bounds.h"

namespace gig::mas {

namespace {

Eigen::MatrixXd FullLaplacian(const CutGraph& g) {
  return Laplacian(g.num_robots, *g.links, g.weights);
}

// L without the links of `cut`, subtracted from the full L in the order given.
Eigen::MatrixXd Without(const CutGraph& g, Eigen::MatrixXd l, const std::vector<int>& cut) {
  for (int k : cut) {
    const Link& link = (*g.links)[k];
    const double w = g.weights(k);
    l(link.i, link.i) -= w;
    l(link.j, link.j) -= w;
    l(link.i, link.j) += w;
    l(link.j, link.i) += w;
  }
  return l;
}

// The largest weighted degree, summed in L's order, so that it equals
// FullLaplacian(g).diagonal().maxCoeff() bit for bit without forming L.
double MaxDegree(const CutGraph& g) {
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(g.num_robots);
  for (size_t k = 0; k < g.links->size(); ++k) {
    const double w = g.weights(static_cast<Eigen::Index>(k));
    degree((*g.links)[k].i) += w;
    degree((*g.links)[k].j) += w;
  }
  return g.num_robots > 0 ? degree.maxCoeff() : 0.0;
}

// λ₂ after a cut, as every routine values it (Lambda2After): 0 for a cut
// that disconnects (from disconnect_min_robots robots on), Lanczos from
// sparse_min_robots on (dense when it fails), else the dense solve of the
// full Laplacian less the cut's links. Both rules need a graph Laplacian
// (weights finite and ≥ 0); otherwise the dense solve, NaN and all.
class CutValuer {
 public:
  CutValuer(const CutGraph& g, const BranchAndBoundOptions& options)
      : g_(g),
        laplacian_(IsGraphLaplacian(g)),
        disconnect_rule_(laplacian_ && g.num_robots >= options.disconnect_min_robots),
        sparse_(laplacian_ && g.num_robots >= options.sparse_min_robots) {}

  bool disconnect_rule() const { return disconnect_rule_; }
  bool dense() const { return !sparse_; }
  // Whether `cut`, valued `value`, is a cut that disconnects (CutResult::disconnects).
  bool Disconnected(const std::vector<int>& cut, double value) const {
    return disconnect_rule_ && value == 0.0 && Disconnects(g_, cut);
  }

  // `full` is FullLaplacian(g) when the caller holds it (an empty matrix or
  // none: formed here if a dense solve is needed).
  double operator()(const std::vector<int>& cut, const Eigen::MatrixXd* full = nullptr) const {
    if (disconnect_rule_ && Disconnects(g_, cut)) return 0.0;
    if (sparse_) {
      std::vector<bool> removed(g_.links->size(), false);
      for (int k : cut) removed[static_cast<size_t>(k)] = true;
      try {
        return LanczosFiedlerSpectrum(g_.num_robots, *g_.links, g_.weights, removed).lambda2;
      } catch (const Error&) {
        // Lanczos did not converge: the dense solve below.
      }
    }
    return AlgebraicConnectivity(Without(g_, full && full->size() > 0 ? *full : FullLaplacian(g_), cut));
  }

 private:
  const CutGraph& g_;
  const bool laplacian_, disconnect_rule_, sparse_;
};

// Keeps every evaluated subset that ties with the least value so far; the
// winner is the lexicographically first of those tying with the final least.
class TieKeeper {
 public:
  void Offer(const std::vector<int>& subset, double value) {
    if (value < best_) {
      best_ = value;
      std::erase_if(near_, [&](const auto& e) { return !WithinTieTolerance(e.second, best_); });
    }
    if (WithinTieTolerance(value, best_)) near_.emplace_back(subset, value);
  }
  double best() const { return best_; }
  bool empty() const { return near_.empty(); }
  const std::pair<std::vector<int>, double>& Winner() const {
    return *std::min_element(near_.begin(), near_.end(),
                             [](const auto& x, const auto& y) { return x.first < y.first; });
  }

 private:
  double best_ = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::vector<int>, double>> near_;
};

CutResult Finish(CutResult r, const TieKeeper& keep) {
  // A NaN λ₂ ties with nothing, so only NaN everywhere leaves no candidate.
  if (keep.empty())
    throw Error("jamming: λ₂ is not a number after every cut (the link weights are not finite)");
  const auto& [links, value] = keep.Winner();
  r.links = links;
  r.value = value;
  return r;
}

// The candidates in the order the greedy heuristic ranks them: largest
// w(u_a − u_b)² first, ties by link index.
std::vector<int> RankByRayleighDrop(const CutGraph& g, const ProjectedSpectrum& s,
                                    const std::vector<int>& among) {
  std::vector<std::pair<double, int>> scored;
  for (int k : among) {
    const Link& l = (*g.links)[k];
    scored.emplace_back(RayleighDrop(s, l.i, l.j, g.weights(k)), k);
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) {
    return x.first > y.first || (x.first == y.first && x.second < y.second);
  });
  std::vector<int> out;
  for (const auto& [score, k] : scored) out.push_back(k);
  return out;
}

// A bound so weak that it prunes nothing, finite so that sums of a few of
// them stay finite.
constexpr double kNoBound = 1e300;

// Bound 6 (SingleLinkByResolvent): the least eigenpairs lifted out of the
// way, and the slack below 1 of the test φ < 1 that excludes a link.
constexpr int kLiftedPairs = 3;
constexpr double kSingleLinkSlack = 1e-6;

// out[p] = the sum of the `count` smallest v[q], q > p, for p ≥ first (∞
// when there are fewer than `count`).
std::vector<double> SmallestSumsBeyond(const std::vector<double>& v, int first, int count) {
  const int m = static_cast<int>(v.size());
  std::vector<double> out(m, std::numeric_limits<double>::infinity());
  std::priority_queue<double> smallest;  // max-heap of the `count` smallest seen
  double sum = 0.0;
  for (int p = m - 1; p >= first; --p) {
    if (static_cast<int>(smallest.size()) == count) out[p] = sum;
    smallest.push(v[p]);
    sum += v[p];
    if (static_cast<int>(smallest.size()) > count) {
      sum -= smallest.top();
      smallest.pop();
    }
  }
  return out;
}

// Depth-first branch and bound over subsets of candidate positions taken in
// ascending order (each subset visited once). A node is a partial cut P; its
// spectrum on 1⊥ bounds every completion (docs/model.md §1a):
//   last link:   λ₂(L_P − w bbᵀ) exactly, from the secular equation;
//   r ≥ 2 links: λ₂(L_P − Σ_{f∈Q} w_f b_f b_fᵀ) ≥ (1/r) Σ_{f∈Q} λ_min(L_P − r w_f b_f b_fᵀ)
//                (λ_min is concave), separable, so the best completion is a sort;
//                and λ₂ > θ when Σ_{f∈Q} φ_f(θ) < 1 (the trace of a PSD
//                matrix bounds its largest eigenvalue), also a sort.
class BranchAndBound {
 public:
  BranchAndBound(const CutGraph& g, int k, const BranchAndBoundOptions& options)
      : g_(g),
        k_(k),
        value_(g, options),
        weights_finite_(g.weights.allFinite()),
        use_resolvent_(g.num_robots >= options.resolvent_min_robots),
        single_link_resolvent_(k == 1 && g.num_robots >= options.single_link_resolvent_min_robots &&
                               weights_finite_) {
    scale_ = std::max(1.0, 2.0 * MaxDegree(g));  // ≥ λ_max
    margin_ = 1e-9 * scale_;
    resolution_ = 1e-10 * scale_;
    leaf_resolution_ = 1e-15 * scale_;
  }

  CutResult Run(CutResult r) {
    // A cut that disconnects, with nothing before it within tolerance of 0:
    // the answer without a spectrum (docs/model.md §1b).
    if (value_.disconnect_rule())
      if (const auto cut = FirstDisconnectingCut(g_, k_, 1e-12 + margin_)) {
        r.links = cut->links;
        r.value = 0.0;
        r.disconnects = true;
        r.subsets_evaluated = 1;
        r.subsets_pruned = r.subsets - 1;
        r.bound_evaluations = cut->subsets_bounded;
        return r;
      }
    full_ = FullLaplacian(g_);
    if (single_link_resolvent_ && SingleLinkByResolvent(r)) {
      CutResult out = Finish(r, keep_);  // every value is a solve of its own, as enumeration's
      out.disconnects = value_.Disconnected(out.links, out.value);
      return out;
    }
    root_ = Checked(SpectrumOnOnesComplement(full_));
    const ProjectedSpectrum& root = root_;
    ++r.eigen_solves;
    ++r.nodes;
    // Incumbents evaluated first: the greedy cut, the iterative greedy cut
    // and the caller's hint. They only lower the first threshold; the tie
    // rule still sees every subset within tolerance of the optimum.
    std::vector<int> greedy = RankByRayleighDrop(g_, root, g_.candidates);
    greedy.resize(k_);
    Warm(greedy, r);
    Warm(IterativeGreedy(root, r), r);
    if (ValidHint()) Warm(g_.hint, r);
    std::vector<int> partial;
    Expand(root, partial, 0, r);
    CutResult out = Finish(r, keep_);
    // The winner's value as enumeration gives it (a dense solve of its
    // Laplacian), whichever way its leaf was valued.
    if (secular_values_) {
      out.value = value_(out.links, &full_);
      ++out.eigen_solves;
    }
    out.disconnects = value_.Disconnected(out.links, out.value);
    return out;
  }

 private:
  double Threshold() const {
    const double b = keep_.best();
    return b + 1e-12 * std::max(1.0, std::abs(b)) + margin_;
  }

  // Evaluates a warm-start subset once and remembers it: a single link by
  // the root's secular equation when the search has the root's spectrum
  // (not in SingleLinkByResolvent), else by its own solve.
  void Warm(std::vector<int> subset, CutResult& r) {
    std::sort(subset.begin(), subset.end());
    if (std::find(warm_.begin(), warm_.end(), subset) != warm_.end()) return;
    if (use_resolvent_ && k_ == 1 && root_.values.size() > 0) {
      const Link& l = (*g_.links)[subset[0]];
      SecularWeights(root_, l.i, l.j, c2_);
      keep_.Offer(subset, LeafValue(root_, subset[0]));
    } else {
      Evaluate(subset, r);
    }
    warm_.push_back(subset);
  }

  // ψ = 1 by the intact graph's resolvent at the threshold (bound 6 of
  // docs/model.md §1a, single_link_resolvent.h): the greedy link and the
  // hint valued first, then every other link tested at once; those the test
  // cannot exclude are valued by their own solve, most promising first, and
  // the test is formed again at the lowered threshold while more than two
  // remain. False when the resolvent cannot be formed (the threshold is not
  // below λ₂ by the margin): the general search goes on from the incumbents,
  // with the work done so far counted.
  bool SingleLinkByResolvent(CutResult& r) {
    const ProjectedSpectrum lowest = LowestOnOnesComplement(full_, kLiftedPairs);
    ++r.eigen_solves;
    ++r.nodes;
    if (lowest.values.size() == 0 || !lowest.values.allFinite()) return false;
    Warm({RankByRayleighDrop(g_, lowest, g_.candidates).front()}, r);
    if (ValidHint()) Warm(g_.hint, r);
    std::vector<int> left;
    for (int f : g_.candidates)
      if (std::find(warm_.begin(), warm_.end(), std::vector<int>{f}) == warm_.end()) left.push_back(f);
    long pruned = 0, evaluated = 0;
    while (!left.empty()) {
      const double theta = Threshold();
      if (!(theta < lowest.lambda2() - margin_)) return false;
      const auto resolvent = SingleLinkResolvent::At(full_, lowest, theta, 0.5 * scale_);
      if (!resolvent) return false;
      std::vector<std::pair<double, int>> survivors;  // (−φ, link)
      for (int f : left) {
        ThrowIfStopRequested();
        const Link& l = (*g_.links)[f];
        ++r.bound_evaluations;
        const double phi = g_.weights(f) * resolvent->Quadratic(l.i, l.j);
        if (!std::isfinite(phi)) return false;
        // φ < 1 excludes the link (its λ₂ is above θ); the slack covers the
        // inverse's rounding, far below it (bound 6).
        if (phi < 1.0 - kSingleLinkSlack)
          ++pruned;
        else
          survivors.emplace_back(-phi, f);
      }
      std::sort(survivors.begin(), survivors.end());
      left.clear();
      for (size_t i = 0; i < survivors.size(); ++i) {
        if (i > 0 && survivors.size() - i > 2 && Threshold() < theta) {
          for (size_t j = i; j < survivors.size(); ++j) left.push_back(survivors[j].second);
          break;
        }
        ThrowIfStopRequested();
        Evaluate({survivors[i].second}, r);
        ++evaluated;
      }
    }
    r.subsets_pruned += pruned;
    r.subsets_evaluated += evaluated + static_cast<long>(warm_.size());
    return true;
  }

  // λ₂ after the node's cut and link f, exactly from the node's spectrum s:
  // the lowest root of its secular equation (c2_ holds f's weights on s),
  // solved to the dense eigen-solver's accuracy (docs/model.md §1a, from
  // kResolventMinRobots robots on, where a dense solve per leaf dominates).
  double LeafValue(const ProjectedSpectrum& s, int f) {
    secular_values_ = true;
    return DowndatedMinEigenvalue(s.values, c2_, g_.weights(f), leaf_resolution_);
  }

  // The iterative greedy cut (IterativeGreedyCut), starting from the root's spectrum.
  std::vector<int> IterativeGreedy(const ProjectedSpectrum& root, CutResult& r) {
    std::vector<int> cut, left = g_.candidates;
    for (int round = 0; round < k_; ++round) {
      const int pick = round == 0 ? RankByRayleighDrop(g_, root, left).front()
                                  : RankByRayleighDrop(g_, SpectrumOf(cut, r), left).front();
      cut.push_back(pick);
      left.erase(std::find(left.begin(), left.end(), pick));
    }
    return cut;
  }

  // Whether the hint is k distinct candidates.
  bool ValidHint() const {
    if (static_cast<int>(g_.hint.size()) != k_) return false;
    std::vector<int> h = g_.hint;
    std::sort(h.begin(), h.end());
    if (std::adjacent_find(h.begin(), h.end()) != h.end()) return false;
    return std::all_of(h.begin(), h.end(), [&](int k) {
      return std::binary_search(g_.candidates.begin(), g_.candidates.end(), k);
    });
  }

  ProjectedSpectrum SpectrumOf(std::vector<int> cut, CutResult& r) {
    std::sort(cut.begin(), cut.end());
    ++r.eigen_solves;
    return Checked(SpectrumOnOnesComplement(Without(g_, full_, cut)));
  }

  // A node's spectrum, from finite weights, is finite; NaN would disable
  // every bound below it.
  ProjectedSpectrum Checked(ProjectedSpectrum s) const {
    GIG_DEBUG_CHECK(!weights_finite_ || s.values.allFinite(),
                    "non-finite spectrum of a finite cut Laplacian in the exact attacker");
    return s;
  }

  void Evaluate(const std::vector<int>& subset, CutResult& r) {
    std::vector<int> sorted = subset;
    std::sort(sorted.begin(), sorted.end());
    keep_.Offer(sorted, value_(sorted, &full_));
    ++r.eigen_solves;
  }

  // Children of `partial` (|partial| = k − r): one more candidate at position ≥ first.
  void Expand(const ProjectedSpectrum& s, std::vector<int>& partial, int first, CutResult& r) {
    ThrowIfStopRequested();  // a search can take hours: a stop request ends it here
    const int m = static_cast<int>(g_.candidates.size());
    const int rem = k_ - static_cast<int>(partial.size());
    if (rem == 1) {
      // Leaves, most promising (by the Rayleigh bound) first.
      std::vector<std::pair<double, int>> order;
      for (int p = first; p < m; ++p) {
        const int f = g_.candidates[p];
        const Link& l = (*g_.links)[f];
        order.emplace_back(s.lambda2() - RayleighDrop(s, l.i, l.j, g_.weights(f)), p);
      }
      std::sort(order.begin(), order.end());
      for (const auto& [ub, p] : order) {
        ThrowIfStopRequested();
        const int f = g_.candidates[p];
        const Link& l = (*g_.links)[f];
        ++r.bound_evaluations;
        SecularWeights(s, l.i, l.j, c2_);
        if (DowndatedMinEigenvalueAbove(s.values, c2_, g_.weights(f), Threshold())) {
          ++r.subsets_pruned;
          continue;
        }
        partial.push_back(f);
        ++r.subsets_evaluated;
        std::vector<int> sorted = partial;
        std::sort(sorted.begin(), sorted.end());
        if (std::find(warm_.begin(), warm_.end(), sorted) == warm_.end()) {  // the warm starts are known
          if (use_resolvent_)
            keep_.Offer(sorted, LeafValue(s, f));  // c2_ is f's, from the test above
          else
            Evaluate(sorted, r);
        }
        partial.pop_back();
      }
      return;
    }
    if (rem == 2 && LastTwoByResolvent(partial, first, r)) return;
    // h[p] = λ_min(L_P − rem·w bbᵀ) for the candidate at position p, and
    // phi[p] = φ_p(θ) = w bᵀ(L_P − θ)⁺b, its secular function at the threshold.
    const double theta = Threshold();
    const bool trace_test = theta < s.values(0);
    std::vector<double> h(m, 0.0), minus_phi(m, 0.0);
    for (int p = first; p < m; ++p) {
      const int f = g_.candidates[p];
      const Link& l = (*g_.links)[f];
      SecularWeights(s, l.i, l.j, c2_);
      h[p] = DowndatedMinEigenvalue(s.values, c2_, rem * g_.weights(f), resolution_);
      if (trace_test) minus_phi[p] = -SecularFunction(s.values, c2_, g_.weights(f), theta);
      // The node's spectrum is finite (checked at the node), so a non-finite
      // bound is a defect: loud in a debug build. In a release build it must
      // never prune: it becomes the weakest bound there is.
      GIG_DEBUG_CHECK(!weights_finite_ || (std::isfinite(h[p]) && std::isfinite(minus_phi[p])),
                      "non-finite bound in the exact attacker's branch and bound");
      if (!std::isfinite(h[p])) h[p] = -kNoBound;
      if (!std::isfinite(minus_phi[p])) minus_phi[p] = -kNoBound;
      ++r.bound_evaluations;
    }
    // The concavity bound: h[p] plus the rem − 1 smallest h beyond p, over rem.
    const std::vector<double> rest = SmallestSumsBeyond(h, first, rem - 1);
    // The trace bound: φ[p] plus the rem − 1 largest φ beyond p below 1
    // means every completion through p stays above θ (docs/model.md §1a).
    const std::vector<double> minus_phi_rest = SmallestSumsBeyond(minus_phi, first, rem - 1);
    std::vector<std::pair<double, int>> children;
    for (int p = first; p < m; ++p)
      if (m - p - 1 >= rem - 1) children.emplace_back((h[p] + rest[p]) / rem, p);  // enough beyond p
    std::sort(children.begin(), children.end());
    for (const auto& [bound, p] : children) {
      if (bound > Threshold() || (trace_test && -(minus_phi[p] + minus_phi_rest[p]) < 1.0)) {
        r.subsets_pruned += Binomial(m - p - 1, rem - 1);
        continue;
      }
      partial.push_back(g_.candidates[p]);
      if (rem == 3 && LastTwoByResolvent(partial, p + 1, r)) {  // no spectrum of the child
        partial.pop_back();
        continue;
      }
      std::vector<int> sorted = partial;
      std::sort(sorted.begin(), sorted.end());
      const ProjectedSpectrum child = SpectrumOf(sorted, r);
      ++r.nodes;
      Expand(child, partial, p + 1, r);
      partial.pop_back();
    }
  }

  // The root's resolvent at a threshold no lower than the current one (it
  // only has to be ≥ to prune validly), formed again once the threshold has
  // fallen by 1 % of the root's λ₂; false when the threshold is not below
  // the root's λ₂ by the margin (no resolvent: the caller falls back).
  bool FreshResolvent() {
    if (!use_resolvent_) return false;
    const double theta = Threshold();
    const double mu1 = root_.lambda2();
    if (!(theta < mu1 - margin_)) return false;
    if (!resolvent_ || theta < resolvent_->theta - 0.01 * mu1) {
      resolvent_ = ResolventAt(root_, theta);
      if (!resolvent_->z.allFinite()) {
        resolvent_.reset();
        return false;
      }
    }
    return true;
  }

  struct Pair {
    double score;  // λ_max(M) at the resolvent's θ: the larger, the further below θ
    int p, q;      // candidate positions, p < q
  };

  // The pairs of candidate positions ≥ first that Z_P cannot exclude: the
  // trace test φ_p + φ_q < 1 first (candidates by decreasing φ, so a row
  // stops at its first failure), then the exact 2 × 2 test.
  std::vector<Pair> PairsNotExcluded(const CutResolvent& zp, int first, CutResult& r) {
    const int m = static_cast<int>(g_.candidates.size());
    std::vector<std::pair<double, int>> by_phi;  // (−φ, position)
    for (int p = first; p < m; ++p) {
      const int f = g_.candidates[p];
      const Link& l = (*g_.links)[f];
      const double phi = g_.weights(f) * zp.Quadratic(l.i, l.j);
      ++r.bound_evaluations;
      by_phi.emplace_back(std::isfinite(phi) ? -phi : -kNoBound, p);
    }
    std::sort(by_phi.begin(), by_phi.end());
    std::vector<Pair> out;
    const int count = static_cast<int>(by_phi.size());
    for (int i = 0; i + 1 < count; ++i) {
      const double phi_i = -by_phi[i].first;
      if (phi_i - by_phi[i + 1].first < 1.0) break;  // and every later row
      ThrowIfStopRequested();
      const int f = g_.candidates[by_phi[i].second];
      const Link& lf = (*g_.links)[f];
      zp.Column(lf.i, lf.j, column_);
      const double wf = g_.weights(f);
      for (int j = i + 1; j < count; ++j) {
        const double phi_j = -by_phi[j].first;
        if (phi_i + phi_j < 1.0) break;
        const int h = g_.candidates[by_phi[j].second];
        const Link& lh = (*g_.links)[h];
        const double cross = std::sqrt(wf * g_.weights(h)) * (column_(lh.i) - column_(lh.j));
        ++r.bound_evaluations;
        if (std::isfinite(cross) && PairStaysAbove(phi_i, phi_j, cross)) continue;
        const int p = std::min(by_phi[i].second, by_phi[j].second);
        const int q = std::max(by_phi[i].second, by_phi[j].second);
        const double score = PairLargestEigenvalue(phi_i, phi_j, cross);
        out.push_back({std::isfinite(score) ? score : kNoBound, p, q});
      }
    }
    return out;
  }

  // The last two links below `partial` (bound 5 of docs/model.md §1a): every
  // pair is decided exactly against the threshold by the resolvent, and only
  // the pairs it cannot exclude are evaluated, most promising first; once the
  // threshold has fallen enough, the rest are tested again against it.
  // Returns false (nothing done) when the resolvent does not apply.
  bool LastTwoByResolvent(const std::vector<int>& partial, int first, CutResult& r) {
    if (!FreshResolvent()) return false;
    auto zp = std::make_unique<CutResolvent>(*resolvent_, *g_.links, g_.weights, partial);
    if (!zp->valid()) return false;
    std::vector<Pair> pairs = PairsNotExcluded(*zp, first, r);
    const long left = static_cast<long>(g_.candidates.size()) - first;
    r.subsets_pruned += Binomial(left, 2) - static_cast<long>(pairs.size());
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      return x.score > y.score || (x.score == y.score && std::pair(x.p, x.q) < std::pair(y.p, y.q));
    });
    double tested_at = zp->theta();
    for (size_t next = 0; next < pairs.size();) {
      ThrowIfStopRequested();
      if (pairs.size() - next > 2 && Threshold() < tested_at - 0.01 * root_.lambda2() &&
          FreshResolvent()) {
        zp = std::make_unique<CutResolvent>(*resolvent_, *g_.links, g_.weights, partial);
        tested_at = zp->theta();
        if (zp->valid()) {
          const auto excluded = std::stable_partition(
              pairs.begin() + static_cast<long>(next), pairs.end(),
              [&](const Pair& x) { return !PairExcluded(*zp, x, r); });
          r.subsets_pruned += pairs.end() - excluded;
          pairs.erase(excluded, pairs.end());
          continue;
        }
      }
      EvaluateLeaf(partial, pairs[next++], r);
    }
    return true;
  }

  // The trace and the exact test of one pair again, against zp.
  bool PairExcluded(const CutResolvent& zp, const Pair& x, CutResult& r) {
    ++r.bound_evaluations;
    const int f = g_.candidates[x.p], h = g_.candidates[x.q];
    const Link& lf = (*g_.links)[f];
    const Link& lh = (*g_.links)[h];
    const double pf = g_.weights(f) * zp.Quadratic(lf.i, lf.j);
    const double ph = g_.weights(h) * zp.Quadratic(lh.i, lh.j);
    zp.Column(lf.i, lf.j, column_);
    const double cross = std::sqrt(g_.weights(f) * g_.weights(h)) * (column_(lh.i) - column_(lh.j));
    if (!std::isfinite(pf) || !std::isfinite(ph) || !std::isfinite(cross)) return false;
    return pf + ph < 1.0 || PairStaysAbove(pf, ph, cross);
  }

  void EvaluateLeaf(const std::vector<int>& partial, const Pair& x, CutResult& r) {
    std::vector<int> sorted = partial;
    sorted.push_back(g_.candidates[x.p]);
    sorted.push_back(g_.candidates[x.q]);
    std::sort(sorted.begin(), sorted.end());
    ++r.subsets_evaluated;
    if (std::find(warm_.begin(), warm_.end(), sorted) == warm_.end()) Evaluate(sorted, r);
  }

  const CutGraph& g_;
  const int k_;
  const CutValuer value_;
  Eigen::MatrixXd full_;  // L, formed once the disconnection rule has not decided
  const bool weights_finite_;  // else every λ₂ is NaN, and the search says so at the end
  const bool use_resolvent_;   // for the last two links (kResolventMinRobots)
  const bool single_link_resolvent_;  // ψ = 1 by SingleLinkByResolvent (kSingleLinkResolventMinRobots)
  double scale_ = 1.0;       // ≥ λ_max: max(1, 2 · the largest weighted degree)
  double margin_ = 0.0;      // numerical safety of every pruning test
  double resolution_ = 0.0;  // of the bisection for the multi-link bound
  double leaf_resolution_ = 0.0;  // of a leaf's value from the secular equation
  bool secular_values_ = false;   // some leaf was valued so (LeafValue)
  TieKeeper keep_;
  std::vector<std::vector<int>> warm_;  // the warm starts, evaluated first, ascending each
  Eigen::VectorXd c2_;                  // secular weights of the link at hand
  ProjectedSpectrum root_;              // the intact graph's spectrum on 1⊥
  std::optional<Resolvent> resolvent_;  // the root's, at some threshold
  Eigen::VectorXd column_;              // Z_P b of the link at hand
};

CutResult Start(const CutGraph& g, int budget) {
  CutResult r;
  r.budget = budget;
  r.candidates = static_cast<int>(g.candidates.size());
  r.cut_size = std::min<int>(budget, static_cast<int>(g.candidates.size()));
  r.subsets = Binomial(static_cast<long>(g.candidates.size()), r.cut_size);
  return r;
}

}  // namespace

long Binomial(long n, long k) {
  if (k < 0 || k > n) return 0;
  const auto cap = static_cast<unsigned __int128>(std::numeric_limits<long>::max());
  unsigned __int128 c = 1;  // c·(n − k + i) stays exact below the cap
  for (long i = 1; i <= k; ++i) {
    c = c * static_cast<unsigned __int128>(n - k + i) / static_cast<unsigned __int128>(i);
    if (c > cap) return std::numeric_limits<long>::max();  // saturates: a count, not used to index
  }
  return static_cast<long>(c);
}

double Lambda2After(const CutGraph& g, const std::vector<int>& cut,
                    const BranchAndBoundOptions& options) {
  return CutValuer(g, options)(cut);  // the cut's links subtracted in the order given, as before
}

CutResult ExactCut(const CutGraph& g, int budget, CutSearch search,
                   const BranchAndBoundOptions& options) {
  CutResult r = Start(g, budget);
  const CutValuer value(g, options);
  if (r.cut_size <= 0) {
    r.value = value({});
    r.eigen_solves = 1;
    r.subsets_evaluated = 1;  // the empty cut
    r.disconnects = value.Disconnected({}, r.value);
    return r;
  }
  if (search == CutSearch::kBranchAndBound) return BranchAndBound(g, r.cut_size, options).Run(r);
  const Eigen::MatrixXd full = value.dense() ? FullLaplacian(g) : Eigen::MatrixXd();
  TieKeeper keep;
  ForEachSubset(g.candidates, r.cut_size, [&](const std::vector<int>& s) {
    ThrowIfStopRequested();
    keep.Offer(s, value(s, &full));
    ++r.eigen_solves;
    ++r.subsets_evaluated;
  });
  CutResult out = Finish(r, keep);
  out.disconnects = value.Disconnected(out.links, out.value);
  return out;
}

CutResult GreedyCut(const CutGraph& g, int budget) {
  CutResult r = Start(g, budget);
  const ProjectedSpectrum s = SpectrumOnOnesComplement(FullLaplacian(g));
  GIG_DEBUG_CHECK(!g.weights.allFinite() || s.values.allFinite(),
                  "non-finite spectrum of a finite Laplacian in the greedy attacker");
  std::vector<int> top = RankByRayleighDrop(g, s, g.candidates);
  top.resize(r.cut_size);
  std::sort(top.begin(), top.end());
  r.links = top;
  r.value = Lambda2After(g, top);
  r.eigen_solves = 2;
  return r;
}

CutResult IterativeGreedyCut(const CutGraph& g, int budget) {
  CutResult r = Start(g, budget);
  const Eigen::MatrixXd full = FullLaplacian(g);
  std::vector<int> cut, left = g.candidates;
  for (int round = 0; round < r.cut_size; ++round) {
    const ProjectedSpectrum s = SpectrumOnOnesComplement(Without(g, full, cut));
    GIG_DEBUG_CHECK(!g.weights.allFinite() || s.values.allFinite(),
                    "non-finite spectrum of a finite Laplacian in the iterative greedy attacker");
    ++r.eigen_solves;
    const int pick = RankByRayleighDrop(g, s, left).front();
    cut.push_back(pick);
    left.erase(std::find(left.begin(), left.end(), pick));
  }
  std::sort(cut.begin(), cut.end());
  r.links = cut;
  const CutValuer value(g, {});
  r.value = value(cut, &full);
  ++r.eigen_solves;
  return r;
}

}  // namespace gig::mas
