// The jamming attacker's optimisation (paper problem Q_Aᵏ) on a weighted
// graph: cut at most ψ links of a candidate set so that λ₂ of what remains is
// smallest. Independent of how the weights came about (positions, realised
// events): every routine takes the link weights and the candidate links.
//
//   ExactCut     the optimum, by branch and bound (default) or by enumerating
//                every ψ-subset; both return the same subset (see the tie
//                rule below). The bounds are derived in docs/model.md §1a.
//   GreedyCut    the paper's heuristic (§6.A): the ψ links with the largest
//                wᵢⱼ(uᵢ − uⱼ)² for one Fiedler vector u of the intact graph.
//   IterativeGreedyCut  one link at a time, recomputing u after each cut.
//
// Ties: among subsets whose λ₂ is within 1e-12 relative (to max(1, |λ₂*|)) of
// the least λ₂* found, the lexicographically first subset of link indices
// (ascending within a subset) wins, whatever the search order. From
// kDisconnectMinRobots robots on, a subset that disconnects the network has
// λ₂ = 0 exactly in both searches (docs/model.md §1b).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gig/mas/model.h"

namespace gig::mas {

struct CutGraph {
  int num_robots = 0;
  const std::vector<Link>* links = nullptr;  // the network's links
  Eigen::VectorXd weights;                   // one per link
  std::vector<int> candidates;               // link indices the attacker may cut, ascending
  // When the graph is the network of the robots left after some were lost,
  // it owns its renumbered links, and model_link maps each of its link
  // indices back to the model's (empty: the indices are the model's).
  std::shared_ptr<const std::vector<Link>> own_links;
  std::vector<int> model_link;
  // A cut the branch and bound evaluates first (e.g. the previous response's
  // best cut, in this graph's link indices); ignored unless it is ψ distinct
  // candidates. It can only make the search faster, never change its result.
  std::vector<int> hint;
};

enum class CutSearch { kBranchAndBound, kEnumerate };

// From this many robots on, the branch and bound decides its last two links
// by the root's resolvent (bound 5 of docs/model.md §1a) instead of one
// spectrum per node: the same cut and value with far fewer eigen-solves (at
// 1,000 robots ψ = 2 about 1 s instead of minutes). Below it the search, and
// so the counts that runs record (subsets pruned, bound evaluations,
// eigen-solves), is the one of the paper cases and examples.
inline constexpr int kResolventMinRobots = 100;

// From this many robots on, both searches value a cut that disconnects the
// network at λ₂ = 0 exactly (not the dense solver's ±1e-14), and the branch
// and bound first tries the disconnection rule (disconnecting_cut.h,
// docs/model.md §1b): when it applies, no spectrum at all. Below it every
// value is as before (the paper cases and examples).
inline constexpr int kDisconnectMinRobots = 100;

// From this many robots on, λ₂ of a cut network (a value the searches
// report, Lambda2After) comes from sparse Lanczos (gig/mas/sparse_spectrum.h)
// instead of a dense solve (docs/performance.md, "5,000 robots"): the same
// value to about 1e-15 of the Laplacian's scale, and both searches use it, so
// they still agree bit for bit.
inline constexpr int kSparseLambda2MinRobots = 1500;

// From this many robots on, a single-link attack (ψ = 1) tests every link
// by the intact graph's resolvent at the threshold, formed from its few least
// eigenpairs and a Cholesky inverse (single_link_resolvent.h, docs/model.md
// §1a, bound 6), instead of the spectrum of every eigenpair: a leaf that the
// test cannot exclude is valued by its own solve, as enumeration values it.
// The same cut and value; at 1,000 robots about a third of the time. Below
// it the search, and the counts runs record, are as before.
inline constexpr int kSingleLinkResolventMinRobots = 500;

// Options of both searches (the names say which part each one moves; 0: always, for tests).
struct BranchAndBoundOptions {
  int resolvent_min_robots = kResolventMinRobots;
  int disconnect_min_robots = kDisconnectMinRobots;
  int sparse_min_robots = kSparseLambda2MinRobots;
  int single_link_resolvent_min_robots = kSingleLinkResolventMinRobots;
};

struct CutResult {
  std::vector<int> links;      // the cut, ascending link indices
  double value = 0.0;          // λ₂ after the cut
  int budget = 0;              // ψ asked for
  int candidates = 0;          // |candidates|
  int cut_size = 0;            // links cut: min(ψ, candidates)
  long eigen_solves = 0;       // dense n×n symmetric eigen-solves
  long bound_evaluations = 0;  // closed-form / secular bounds (no eigen-solve)
  long nodes = 0;              // search nodes whose spectrum was computed
  long subsets = 0;            // C(candidates, cut_size)
  long subsets_evaluated = 0;  // whose λ₂ was computed (each once)
  long subsets_pruned = 0;     // never evaluated: a bound excluded them
  bool disconnects = false;    // the cut disconnects the network: value 0 exactly (kDisconnectMinRobots)
};

CutResult ExactCut(const CutGraph& g, int budget, CutSearch search = CutSearch::kBranchAndBound,
                   const BranchAndBoundOptions& options = {});
CutResult GreedyCut(const CutGraph& g, int budget);
CutResult IterativeGreedyCut(const CutGraph& g, int budget);

// λ₂ of the graph without the links in `cut`; the one evaluation every
// routine above uses, so equal subsets give bit-equal values: 0 when the cut
// disconnects (from options.disconnect_min_robots robots on, links of weight
// ≥ 0), by Lanczos from options.sparse_min_robots on, else a dense solve.
double Lambda2After(const CutGraph& g, const std::vector<int>& cut,
                    const BranchAndBoundOptions& options = {});

// Whether value a is a tie with (or better than) b under the tie rule.
inline bool WithinTieTolerance(double a, double best) {
  return a <= best + 1e-12 * std::max(1.0, std::abs(best));
}

// Calls visit(subset) for every k-subset of `items`, in lexicographic order.
template <typename Visit>
void ForEachSubset(const std::vector<int>& items, int k, Visit visit) {
  const int n = static_cast<int>(items.size());
  if (k > n || k < 0) return;
  std::vector<int> idx(k);
  for (int i = 0; i < k; ++i) idx[i] = i;
  std::vector<int> subset(k);
  while (true) {
    for (int i = 0; i < k; ++i) subset[i] = items[idx[i]];
    visit(subset);
    int i = k - 1;
    while (i >= 0 && idx[i] == n - k + i) --i;
    if (i < 0) return;
    ++idx[i];
    for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

// C(n, k), 0 outside 0 ≤ k ≤ n, saturating at the largest long.
long Binomial(long n, long k);

}  // namespace gig::mas
