#include "robot_search.h"

#include <algorithm>
#include <cmath>

#include "gig/stopping.h"
#include "removal_bounds.h"
#include "smallest_sums.h"
#include "tie_rule.h"

namespace gig::mas {

namespace {

constexpr const char* kWho = "node attacker";

// Pairs are tested from the whole Z = (L − t)⁺ (n² numbers, 50 MB at this
// size: as much as the node's eigenvectors); beyond, from blocks of rows.
constexpr int kWholeResolventMaxRobots = 2500;
// Z is recomputed at the lower threshold after this many tests.
constexpr long kTestsPerResolvent = 256;

class RobotBranchAndBound {
 public:
  RobotBranchAndBound(const AttackGraph& g, int k) : g_(g), k_(k), root_(MakeNode(g, {})) {
    const double scale = MaxDegreeScale(root_);
    margin_ = 1e-9 * scale;
    resolution_ = 1e-10 * scale;
  }

  RemovalResult Run(RemovalResult r) {
    ++r.eigen_solves;
    ++r.nodes;
    // Incumbents first: the ψ robots with the least Rayleigh bounds, and
    // one robot at a time by the same bound. They only lower the first
    // threshold; the tie rule still sees every set within tolerance.
    std::vector<std::pair<double, int>> single;
    for (int v : g_.robot_candidates)
      single.emplace_back(RayleighAfter(root_, {Local(root_, v)}, {}), v);
    std::stable_sort(single.begin(), single.end());
    std::vector<int> top;
    for (int i = 0; i < k_; ++i) top.push_back(single[static_cast<std::size_t>(i)].second);
    Warm(top, r);
    Warm(IterativeRayleigh(r), r);
    if (ValidHint()) Warm(g_.hint, r);
    Expand(root_, 0, r);
    const auto& [robots, value] = keep_.Winner(kWho);
    r.attack.robots = robots;
    r.value = value;
    return r;
  }

 private:
  static int Local(const SearchNode& node, int robot) {
    return node.net.local[static_cast<std::size_t>(robot)];
  }
  double Threshold() const { return keep_.Threshold(margin_); }

  std::vector<int> IterativeRayleigh(RemovalResult& r) {
    std::vector<int> chosen;
    SearchNode node = root_;
    for (int round = 0; round < k_; ++round) {
      double best = std::numeric_limits<double>::infinity();
      int pick = -1;
      for (int v : g_.robot_candidates) {
        if (std::find(chosen.begin(), chosen.end(), v) != chosen.end()) continue;
        const double ub = RayleighAfter(node, {Local(node, v)}, {});
        if (pick < 0 || ub < best) {
          best = ub;
          pick = v;
        }
      }
      chosen.push_back(pick);
      if (round + 1 < k_) {
        std::vector<int> sorted = chosen;
        std::sort(sorted.begin(), sorted.end());
        node = MakeNode(g_, AttackSet{{}, sorted});
        ++r.eigen_solves;
      }
    }
    return chosen;
  }

  bool ValidHint() const {
    if (static_cast<int>(g_.hint.size()) != k_) return false;
    std::vector<int> h = g_.hint;
    std::sort(h.begin(), h.end());
    if (std::adjacent_find(h.begin(), h.end()) != h.end()) return false;
    return std::all_of(h.begin(), h.end(), [&](int v) {
      return std::binary_search(g_.robot_candidates.begin(), g_.robot_candidates.end(), v);
    });
  }

  void Warm(std::vector<int> robots, RemovalResult& r) {
    std::sort(robots.begin(), robots.end());
    if (std::find(warm_.begin(), warm_.end(), robots) != warm_.end()) return;
    Evaluate(robots, r);
    warm_.push_back(robots);
  }

  void Evaluate(const std::vector<int>& robots, RemovalResult& r) {
    keep_.Offer(robots, Lambda2Remaining(g_, AttackSet{{}, robots}));
    ++r.eigen_solves;
  }

  // A full set reached in the tree: evaluated once (the warm starts already were).
  void Reach(std::vector<int> robots, RemovalResult& r) {
    std::sort(robots.begin(), robots.end());
    ++r.subsets_evaluated;
    if (std::find(warm_.begin(), warm_.end(), robots) == warm_.end()) Evaluate(robots, r);
  }

  std::vector<int> With(const SearchNode& node, std::initializer_list<int> more) const {
    std::vector<int> out = node.attack.robots;
    out.insert(out.end(), more);
    return out;
  }

  void Expand(const SearchNode& node, int first, RemovalResult& r) {
    ThrowIfStopRequested();
    const int rem = k_ - static_cast<int>(node.attack.robots.size());
    if (rem == 1) return Leaves(node, first, r);
    if (rem == 2) return Pairs(node, first, r);
    Deeper(node, first, rem, r);
  }

  // The last robot: each candidate tested exactly against the threshold.
  void Leaves(const SearchNode& node, int first, RemovalResult& r) {
    const auto& cands = g_.robot_candidates;
    const int m = static_cast<int>(cands.size());
    std::vector<std::pair<double, int>> order;
    for (int p = first; p < m; ++p)
      order.emplace_back(RayleighAfter(node, {Local(node, cands[p])}, {}), p);
    std::stable_sort(order.begin(), order.end());
    for (const auto& [ub, p] : order) {
      (void)ub;
      ThrowIfStopRequested();
      ++r.bound_evaluations;
      const Resolvent z(node, Threshold(), false);
      if (CertainlyAbove(node, z, {Local(node, cands[p])}, {}, margin_)) {
        ++r.subsets_pruned;
        continue;
      }
      Reach(With(node, {cands[p]}), r);
    }
  }

  // The last two robots: every pair tested exactly (no child spectrum).
  void Pairs(const SearchNode& node, int first, RemovalResult& r) {
    const auto& cands = g_.robot_candidates;
    const int m = static_cast<int>(cands.size());
    std::vector<std::pair<double, std::pair<int, int>>> order;
    for (int p = first; p < m; ++p)
      for (int q = p + 1; q < m; ++q)
        order.push_back(
            {RayleighAfter(node, {Local(node, cands[p]), Local(node, cands[q])}, {}), {p, q}});
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    const bool whole = node.size() <= kWholeResolventMaxRobots;
    auto z = std::make_unique<Resolvent>(node, Threshold(), whole);
    long since = 0;
    for (const auto& [ub, pq] : order) {
      (void)ub;
      ThrowIfStopRequested();
      if (++since > kTestsPerResolvent && Threshold() < z->t()) {
        z = std::make_unique<Resolvent>(node, Threshold(), whole);
        since = 0;
      }
      ++r.bound_evaluations;
      // A test at a threshold above today's is still valid (thresholds only fall).
      const int a = cands[pq.first], b = cands[pq.second];
      if (CertainlyAbove(node, *z, {Local(node, a), Local(node, b)}, {}, margin_)) {
        ++r.subsets_pruned;
        continue;
      }
      Reach(With(node, {a, b}), r);
    }
  }

  // Three or more robots left: the concavity bound (docs/model.md),
  //   λ₂(G − Q) ≥ (1/r) Σ_{q∈Q} λ_min{L − r E_q on x ⊥ 1, x_q = 0},
  // separable, so the best completion through each child is a sort.
  void Deeper(const SearchNode& node, int first, int rem, RemovalResult& r) {
    const auto& cands = g_.robot_candidates;
    const int m = static_cast<int>(cands.size());
    std::vector<double> h(static_cast<std::size_t>(m), 0.0);
    for (int p = first; p < m; ++p) {
      h[p] = RemovalLowerValue(node, Local(node, cands[p]), rem, margin_, resolution_);
      ++r.bound_evaluations;
    }
    const std::vector<double> rest = SmallestSumsBeyond(h, first, rem - 1);
    std::vector<std::pair<double, int>> children;
    for (int p = first; p < m; ++p)
      if (m - p - 1 >= rem - 1) children.emplace_back((h[p] + rest[p]) / rem, p);
    std::stable_sort(children.begin(), children.end());
    for (const auto& [bound, p] : children) {
      if (bound > Threshold()) {
        r.subsets_pruned += Binomial(m - p - 1, rem - 1);
        continue;
      }
      std::vector<int> robots = With(node, {cands[p]});
      std::sort(robots.begin(), robots.end());
      const SearchNode child = MakeNode(g_, AttackSet{{}, robots});
      ++r.eigen_solves;
      ++r.nodes;
      Expand(child, p + 1, r);
    }
  }

  const AttackGraph& g_;
  const int k_;
  const SearchNode root_;
  double margin_ = 0.0;      // numerical safety of every pruning test
  double resolution_ = 0.0;  // of the bisection for the concavity bound
  TieKeeper keep_;
  std::vector<std::vector<int>> warm_;
};

RemovalResult Start(const AttackGraph& g, int budget) {
  RemovalResult r;
  r.budget = budget;
  r.candidates = static_cast<int>(g.robot_candidates.size());
  r.removed = std::min(budget, r.candidates);
  r.subsets = Binomial(r.candidates, r.removed);
  return r;
}

}  // namespace

const char* ToString(RemovalSearch search) {
  return search == RemovalSearch::kEnumerate ? "enumerate" : "branch-and-bound";
}

RemovalResult ExactRobotRemoval(const AttackGraph& g, int budget, RemovalSearch search) {
  RemovalResult r = Start(g, budget);
  if (r.removed <= 0) {
    r.value = Lambda2Remaining(g, {});
    r.eigen_solves = 1;
    r.subsets_evaluated = 1;
    return r;
  }
  if (search == RemovalSearch::kBranchAndBound) return RobotBranchAndBound(g, r.removed).Run(r);
  TieKeeper keep;
  ForEachSubset(g.robot_candidates, r.removed, [&](const std::vector<int>& s) {
    ThrowIfStopRequested();
    keep.Offer(s, Lambda2Remaining(g, AttackSet{{}, s}));
    ++r.eigen_solves;
    ++r.subsets_evaluated;
  });
  const auto& [robots, value] = keep.Winner(kWho);
  r.attack.robots = robots;
  r.value = value;
  return r;
}

RemovalResult GreedyRobotRemoval(const AttackGraph& g, int budget) {
  RemovalResult r = Start(g, budget);
  AttackGraph left = g;
  std::vector<int> removed;
  for (int round = 0; round < r.removed; ++round) {
    const RemovalResult one = ExactRobotRemoval(left, 1);
    r.eigen_solves += one.eigen_solves;
    r.bound_evaluations += one.bound_evaluations;
    const int v = one.attack.robots.front();
    removed.push_back(v);
    std::erase(left.present, v);
    std::erase(left.robot_candidates, v);
  }
  std::sort(removed.begin(), removed.end());
  r.attack.robots = removed;
  r.value = Lambda2Remaining(g, r.attack);
  ++r.eigen_solves;
  return r;
}

}  // namespace gig::mas
