#include "mixed_search.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "gig/stopping.h"
#include "removal_bounds.h"
#include "smallest_sums.h"
#include "spectral_bounds.h"
#include "tie_rule.h"

namespace gig::mas {

namespace {

constexpr const char* kMixedWho = "mixed attacker";
constexpr double kNoBound = -1e300;

// The items in search order: candidate links, then candidate robots.
struct Item {
  bool robot = false;
  int index = 0;  // model link or model robot
  double cost = 0.0;
  int key = 0;    // for the tie rule
};

std::vector<Item> ItemsOf(const CostedGraph& g) {
  std::vector<Item> items;
  const int links = static_cast<int>(g.graph.links->size());
  for (int k : g.graph.link_candidates)
    items.push_back({false, k, g.link_cost[static_cast<std::size_t>(k)], k});
  for (int r : g.graph.robot_candidates)
    items.push_back({true, r, g.robot_cost[static_cast<std::size_t>(r)], links + r});
  return items;
}

// The search state shared by both searches: the set so far, its cost, and
// which robots it removed (a link at one of them is not added) and which
// robots its links touch (such a robot is not removed).
struct Partial {
  AttackSet attack;
  std::vector<int> keys;
  double cost = 0.0;
};

class Search {
 public:
  Search(const CostedGraph& g, bool bound) : g_(g), bound_(bound), items_(ItemsOf(g)) {
    touched_.assign(static_cast<std::size_t>(g.graph.num_robots), 0);
    removed_.assign(static_cast<std::size_t>(g.graph.num_robots), false);
  }

  MixedResult Run() {
    MixedResult r;
    r.budget = g_.budget;
    r.candidates = static_cast<int>(items_.size());
    Partial none;
    if (bound_) {
      const SearchNode root = MakeNode(g_.graph, {});
      ++r.nodes;
      ++r.eigen_solves;
      const double scale = MaxDegreeScale(root);
      margin_ = 1e-9 * scale;
      resolution_ = 1e-10 * scale;
      Offer(none, r);
      Warm(root, r);
      Expand(root, none, 0, r);
    } else {
      Offer(none, r);
      Enumerate(none, 0, r);
    }
    const auto& [keys, value] = keep_.Winner(kMixedWho);
    const int links = static_cast<int>(g_.graph.links->size());
    for (int key : keys) (key < links ? r.attack.links : r.attack.robots).push_back(key < links ? key : key - links);
    // The cost of the winner, added in item order as the search did.
    for (const Item& it : items_)
      if (std::binary_search(keys.begin(), keys.end(), it.key)) r.cost += it.cost;
    r.value = value;
    return r;
  }

 private:
  bool Fits(const Partial& p, const Item& it) const {
    if (!WithinBudget(p.cost + it.cost, g_.budget)) return false;
    if (it.robot) return touched_[static_cast<std::size_t>(it.index)] == 0;
    const Link& l = (*g_.graph.links)[static_cast<std::size_t>(it.index)];
    return !removed_[static_cast<std::size_t>(l.i)] && !removed_[static_cast<std::size_t>(l.j)];
  }
  void Push(Partial& p, const Item& it) {
    (it.robot ? p.attack.robots : p.attack.links).push_back(it.index);
    p.keys.push_back(it.key);
    p.cost += it.cost;
    if (it.robot) {
      removed_[static_cast<std::size_t>(it.index)] = true;
    } else {
      const Link& l = (*g_.graph.links)[static_cast<std::size_t>(it.index)];
      ++touched_[static_cast<std::size_t>(l.i)];
      ++touched_[static_cast<std::size_t>(l.j)];
    }
  }
  void Pop(Partial& p, const Item& it, double cost_before) {
    (it.robot ? p.attack.robots : p.attack.links).pop_back();
    p.keys.pop_back();
    p.cost = cost_before;
    if (it.robot) {
      removed_[static_cast<std::size_t>(it.index)] = false;
    } else {
      const Link& l = (*g_.graph.links)[static_cast<std::size_t>(it.index)];
      --touched_[static_cast<std::size_t>(l.i)];
      --touched_[static_cast<std::size_t>(l.j)];
    }
  }

  void Offer(const Partial& p, MixedResult& r) {
    keep_.Offer(p.keys, Lambda2Remaining(g_.graph, p.attack));
    ++r.eigen_solves;
    ++r.sets_evaluated;
  }

  void Enumerate(Partial& p, int first, MixedResult& r) {
    for (int i = first; i < static_cast<int>(items_.size()); ++i) {
      const Item& it = items_[static_cast<std::size_t>(i)];
      if (!Fits(p, it)) continue;
      ThrowIfStopRequested();
      const double before = p.cost;
      Push(p, it);
      Offer(p, r);
      Enumerate(p, i + 1, r);
      Pop(p, it, before);
    }
  }

  // Whether some item at position ≥ first fits after p.
  bool AnyFits(const Partial& p, int first) const {
    for (int i = first; i < static_cast<int>(items_.size()); ++i)
      if (Fits(p, items_[static_cast<std::size_t>(i)])) return true;
    return false;
  }

  // h_j(q) for the item at position i in the node: λ_min of L − j·E_q over
  // x ⊥ 1 (and x_q = 0 for a robot); kNoBound when the item is not in the node.
  double Term(const SearchNode& node, const Item& it, int j, MixedResult& r) {
    ++r.bound_evaluations;
    if (it.robot) {
      const int v = node.net.local[static_cast<std::size_t>(it.index)];
      return v < 0 ? kNoBound : RemovalLowerValue(node, v, j, margin_, resolution_);
    }
    const Link& l = (*g_.graph.links)[static_cast<std::size_t>(it.index)];
    const int a = node.net.local[static_cast<std::size_t>(l.i)];
    const int b = node.net.local[static_cast<std::size_t>(l.j)];
    if (a < 0 || b < 0 || node.size() < 2) return kNoBound;
    const double w = g_.graph.weights(it.index);
    const double h = DowndatedMinEigenvalue(node.spectrum, a, b, j * w, resolution_);
    return std::isfinite(h) ? h - margin_ : kNoBound;
  }

  // An incumbent before the search: items added one at a time, each the
  // affordable one whose Rayleigh bound at the root (the root's Fiedler
  // vector restricted to what remains) is least, until none fits. It only
  // lowers the first threshold; the tie rule still sees every set.
  void Warm(const SearchNode& root, MixedResult& r) {
    Partial p;
    std::vector<int> robots, links;  // the root's local indices
    std::vector<std::size_t> chosen;
    while (true) {
      double best = std::numeric_limits<double>::infinity();
      std::size_t pick = items_.size();
      for (std::size_t i = 0; i < items_.size(); ++i) {
        const Item& it = items_[i];
        if (std::find(chosen.begin(), chosen.end(), i) != chosen.end() || !Fits(p, it)) continue;
        std::vector<int> rs = robots, ls = links;
        if (it.robot) {
          rs.push_back(root.net.local[static_cast<std::size_t>(it.index)]);
        } else {
          const auto& ml = root.net.model_link;
          const auto at = std::find(ml.begin(), ml.end(), it.index);
          if (at == ml.end()) continue;
          ls.push_back(static_cast<int>(at - ml.begin()));
        }
        const double ub = RayleighAfter(root, rs, ls);
        if (ub < best) {
          best = ub;
          pick = i;
        }
      }
      if (pick == items_.size()) break;
      const Item& it = items_[pick];
      if (it.robot) {
        robots.push_back(root.net.local[static_cast<std::size_t>(it.index)]);
      } else {
        const auto& ml = root.net.model_link;
        links.push_back(static_cast<int>(std::find(ml.begin(), ml.end(), it.index) - ml.begin()));
      }
      chosen.push_back(pick);
      Push(p, it);
    }
    if (chosen.empty()) return;
    Partial sorted;
    for (std::size_t i : chosen) {
      const Item& it = items_[i];
      (it.robot ? sorted.attack.robots : sorted.attack.links).push_back(it.index);
      sorted.keys.push_back(it.key);
    }
    std::sort(sorted.attack.links.begin(), sorted.attack.links.end());
    std::sort(sorted.attack.robots.begin(), sorted.attack.robots.end());
    std::sort(sorted.keys.begin(), sorted.keys.end());
    keep_.Offer(sorted.keys, Lambda2Remaining(g_.graph, sorted.attack));
    ++r.eigen_solves;
    // Undo the marks Push left (the search starts from the empty set).
    for (auto i = chosen.rbegin(); i != chosen.rend(); ++i) Pop(p, items_[*i], 0.0);
  }

  // The trace bound at θ = the threshold (< μ₁): with Z = (L − θ)⁺ on 1⊥,
  // λ₂(G − R − F) ≥ λ_min(L − E) on 1⊥ (x_R = 0 relaxed) is above θ when
  // trace(Z E) = Σ_f w_f b_fᵀZb_f + Σ_{r∈R} Σ_u w_ur Z_uu < 1 (E ⪰ 0), a sum
  // of one term φ per item (docs/model.md §20). settled[i]: φ_i plus the
  // most − 1 largest φ beyond i (all of them when fewer) is below 1.
  std::vector<bool> TraceSettled(const SearchNode& node, int first, int most, MixedResult& r) const {
    const int m = static_cast<int>(items_.size());
    std::vector<bool> settled(static_cast<std::size_t>(m), false);
    const double theta = keep_.Threshold(margin_);
    if (node.size() < 3 || !(theta < node.lambda2() - margin_)) return settled;
    const Eigen::VectorXd g = (node.spectrum.values.array() - theta).inverse().matrix();
    const Eigen::MatrixXd& q = node.spectrum.by_robot;  // column a: every qᵢ(a)
    const Eigen::VectorXd diag = (q.cwiseAbs2().transpose() * g);  // Z_aa
    std::vector<double> phi(static_cast<std::size_t>(m), 0.0);
    for (int i = first; i < m; ++i) {
      const Item& it = items_[static_cast<std::size_t>(i)];
      ++r.bound_evaluations;
      if (it.robot) {
        const int v = node.net.local[static_cast<std::size_t>(it.index)];
        if (v < 0) continue;
        for (const auto& [u, w] : node.neighbours[static_cast<std::size_t>(v)]) phi[static_cast<std::size_t>(i)] += w * diag(u);
      } else {
        const Link& l = (*g_.graph.links)[static_cast<std::size_t>(it.index)];
        const int a = node.net.local[static_cast<std::size_t>(l.i)];
        const int b = node.net.local[static_cast<std::size_t>(l.j)];
        if (a < 0 || b < 0) continue;  // not in the node: never added
        phi[static_cast<std::size_t>(i)] = g_.graph.weights(it.index) * (q.col(a) - q.col(b)).cwiseAbs2().dot(g);
      }
      if (!std::isfinite(phi[static_cast<std::size_t>(i)])) return std::vector<bool>(static_cast<std::size_t>(m), false);
    }
    // The most − 1 largest φ beyond i, scanning from the end (a min-heap).
    std::priority_queue<double, std::vector<double>, std::greater<double>> largest;
    double sum = 0.0;
    for (int i = m - 1; i >= first; --i) {
      settled[static_cast<std::size_t>(i)] = phi[static_cast<std::size_t>(i)] + sum < 1.0 - 1e-9;
      largest.push(phi[static_cast<std::size_t>(i)]);
      sum += phi[static_cast<std::size_t>(i)];
      if (static_cast<int>(largest.size()) > most - 1) {
        sum -= largest.top();
        largest.pop();
      }
    }
    return settled;
  }

  // Children of the node's set p: one more item at position ≥ first. A
  // child's subtree holds sets of j = 1, 2, … items beyond p (as many as the
  // cheapest costs allow); each is bounded by the concavity bound.
  void Expand(const SearchNode& node, Partial& p, int first, MixedResult& r) {
    ThrowIfStopRequested();
    const int m = static_cast<int>(items_.size());
    // The most items any completion can hold, from the cheapest costs beyond first.
    std::vector<double> costs;
    for (int i = first; i < m; ++i) costs.push_back(items_[static_cast<std::size_t>(i)].cost);
    std::sort(costs.begin(), costs.end());
    int most = 0;
    double spent = p.cost;
    for (double c : costs) {
      if (!WithinBudget(spent + c, g_.budget)) break;
      spent += c;
      ++most;
    }
    if (most == 0) return;
    // The trace bound first (cheap): every set through item i is above the
    // threshold when φ_i plus the most − 1 largest φ beyond i is below 1.
    const std::vector<bool> settled = TraceSettled(node, first, most, r);
    bool open = false;
    for (int i = first; i < m; ++i)
      open = open || (!settled[static_cast<std::size_t>(i)] && Fits(p, items_[static_cast<std::size_t>(i)]));
    // bound[i]: the concavity bound, the least over every j, of the subtree through item i.
    std::vector<double> bound(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
    for (int j = 1; open && j <= most; ++j) {
      std::vector<double> h(static_cast<std::size_t>(m), 0.0);
      for (int i = first; i < m; ++i) h[static_cast<std::size_t>(i)] = Term(node, items_[static_cast<std::size_t>(i)], j, r);
      const std::vector<double> rest = SmallestSumsBeyond(h, first, j - 1);
      for (int i = first; i < m; ++i) {
        const auto at = static_cast<std::size_t>(i);
        bound[at] = std::min(bound[at], (h[at] + rest[at]) / j);
      }
    }
    for (int i = first; i < m; ++i) {
      const Item& it = items_[static_cast<std::size_t>(i)];
      if (!Fits(p, it)) continue;
      if (settled[static_cast<std::size_t>(i)] || bound[static_cast<std::size_t>(i)] > keep_.Threshold(margin_)) {
        ++r.sets_pruned_at;
        continue;
      }
      const double before = p.cost;
      Push(p, it);
      if (!AnyFits(p, i + 1)) {
        // A leaf: tested exactly against the threshold before any eigen-solve.
        ++r.bound_evaluations;
        if (!LeafAbove(node, it)) Offer(p, r);
        else ++r.sets_pruned_at;
      } else {
        Offer(p, r);
        AttackSet sorted = p.attack;
        std::sort(sorted.links.begin(), sorted.links.end());
        std::sort(sorted.robots.begin(), sorted.robots.end());
        const SearchNode child = MakeNode(g_.graph, sorted);
        ++r.nodes;
        ++r.eigen_solves;
        Expand(child, p, i + 1, r);
      }
      Pop(p, it, before);
    }
  }

  // Whether the node's network without this one item is certainly above the threshold.
  bool LeafAbove(const SearchNode& node, const Item& it) const {
    const Resolvent z(node, keep_.Threshold(margin_), false);
    if (it.robot) {
      const int v = node.net.local[static_cast<std::size_t>(it.index)];
      return v >= 0 && CertainlyAbove(node, z, {v}, {}, margin_);
    }
    const auto& ml = node.net.model_link;
    const auto at = std::find(ml.begin(), ml.end(), it.index);
    if (at == ml.end()) return false;
    return CertainlyAbove(node, z, {}, {static_cast<int>(at - ml.begin())}, margin_);
  }

  const CostedGraph& g_;
  const bool bound_;
  const std::vector<Item> items_;
  std::vector<int> touched_;
  std::vector<bool> removed_;
  double margin_ = 0.0;
  double resolution_ = 0.0;
  TieKeeper keep_;
};

// The feasible sets, as Search::Enumerate walks them.
class FeasibleSets {
 public:
  FeasibleSets(const CostedGraph& g, long limit, const std::function<void(const AttackSet&)>& visit)
      : g_(g), items_(ItemsOf(g)), limit_(limit), visit_(visit) {
    removed_.assign(static_cast<std::size_t>(g.graph.num_robots), false);
    touched_.assign(static_cast<std::size_t>(g.graph.num_robots), 0);
  }
  long Run() {
    Visit();
    Walk(0, 0.0);
    return count_;
  }

 private:
  void Visit() {
    if (++count_ > limit_) return;
    AttackSet sorted = set_;
    std::sort(sorted.links.begin(), sorted.links.end());
    std::sort(sorted.robots.begin(), sorted.robots.end());
    visit_(sorted);
  }
  void Walk(int first, double cost) {
    for (int i = first; i < static_cast<int>(items_.size()) && count_ <= limit_; ++i) {
      const Item& it = items_[static_cast<std::size_t>(i)];
      if (!WithinBudget(cost + it.cost, g_.budget)) continue;
      const Link* l = it.robot ? nullptr : &(*g_.graph.links)[static_cast<std::size_t>(it.index)];
      if (it.robot ? touched_[static_cast<std::size_t>(it.index)] > 0
                   : removed_[static_cast<std::size_t>(l->i)] || removed_[static_cast<std::size_t>(l->j)])
        continue;
      ThrowIfStopRequested();
      if (it.robot) {
        removed_[static_cast<std::size_t>(it.index)] = true;
        set_.robots.push_back(it.index);
      } else {
        ++touched_[static_cast<std::size_t>(l->i)];
        ++touched_[static_cast<std::size_t>(l->j)];
        set_.links.push_back(it.index);
      }
      Visit();
      Walk(i + 1, cost + it.cost);
      if (it.robot) {
        removed_[static_cast<std::size_t>(it.index)] = false;
        set_.robots.pop_back();
      } else {
        --touched_[static_cast<std::size_t>(l->i)];
        --touched_[static_cast<std::size_t>(l->j)];
        set_.links.pop_back();
      }
    }
  }

  const CostedGraph& g_;
  const std::vector<Item> items_;
  const long limit_;
  const std::function<void(const AttackSet&)>& visit_;
  std::vector<bool> removed_;
  std::vector<int> touched_;
  AttackSet set_;
  long count_ = 0;
};

}  // namespace

long ForEachFeasibleAttack(const CostedGraph& g, long limit,
                           const std::function<void(const AttackSet&)>& visit) {
  return FeasibleSets(g, limit, visit).Run();
}

MixedResult ExactMixedAttack(const CostedGraph& g, RemovalSearch search) {
  return Search(g, search == RemovalSearch::kBranchAndBound).Run();
}

}  // namespace gig::mas
