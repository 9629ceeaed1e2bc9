#include "gig/finite/memory_plan.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "gig/finite/bitset_table.h"
#include "gig/finite/polytope_vertices.h"

namespace gig::finite {
namespace {

constexpr double kDouble = 8.0;
// A sparse LP coefficient as a triplet (row, column, value).
constexpr double kTriplet = 16.0;
// One recorded probability as JSON: a map node keyed by the action's name.
constexpr double kJsonEntry = 120.0;
// A solved vertex's bookkeeping beyond its coordinates and labels: the vector
// headers, the node of the map of solved vertices, allocation overhead.
constexpr double kVertexOverhead = 200.0;

std::string CountText(double x) {
  char out[32];
  std::snprintf(out, sizeof out, x < 1e7 ? "%.0f" : "%.3g", x);
  return out;
}

std::string Shape(int m, int n) { return CountText(m) + "×" + CountText(n); }

double Saturated(std::size_t x) {
  return x == std::numeric_limits<std::size_t>::max() ? std::numeric_limits<double>::infinity()
                                                      : static_cast<double>(x);
}

}  // namespace

std::size_t MostVertices(int d, int k) {
  if (d < 1 || k <= d) return 0;
  const int floor_half = d / 2, ceil_half = d - d / 2;
  const std::size_t a = BinomialSaturating(k - ceil_half, floor_half);
  const std::size_t b = BinomialSaturating(k - floor_half - 1, ceil_half - 1);
  return a > std::numeric_limits<std::size_t>::max() - b ? std::numeric_limits<std::size_t>::max()
                                                         : a + b;
}

MemoryPlan TableMemory(const std::vector<int>& action_counts) {
  double profiles = 1.0;
  for (int k : action_counts) profiles *= k;
  const double players = static_cast<double>(action_counts.size());
  return {{kDouble * players * profiles,
           "for the payoff tables (" + CountText(players) + " of " + CountText(profiles) + " profiles)"}};
}

MemoryPlan LemkeHowsonMemory(int m, int n) {
  const double mn = static_cast<double>(m) * n, labels = static_cast<double>(m) + n;
  return {{kDouble * 3.0 * mn, "for Lemke–Howson's copies of the " + Shape(m, n) + " payoffs"},
          {kDouble * labels * (labels + 1.0),
           "for its two tableaux of " + CountText(labels + 1.0) + " columns"}};
}

MemoryPlan EnumerationMemory(int m, int n) {
  const int k = m + n;
  // The bases a polytope's search visits are the vertices of the perturbed,
  // simple polytope (gig/finite/pivoting_vertices.h), d-dimensional with
  // m + n facets: at most the upper bound theorem's count and C(m+n, d); its
  // vertices are at most as many.
  const double p = std::min(Saturated(BinomialSaturating(k, m)), Saturated(MostVertices(m, k)));
  const double q = std::min(Saturated(BinomialSaturating(k, n)), Saturated(MostVertices(n, k)));
  const int words = (k + 63) / 64;  // a basis and a label set alike: one bit per label
  // Per basis: its key in the visited set, a label set (at most one per
  // basis), its place on the search's stack, its set of edges already known
  // and whether it repeats a vertex (vectors: up to twice their size).
  const double per_basis = 2.0 * BitsetTable::BytesPerString(words) + 2.0 * sizeof(std::size_t) +
                           2.0 * (sizeof(std::uint64_t) * words + 1.0);
  const double vertices = (p + q) * per_basis;
  // Per equilibrium: its pair of indices, the two vertices solved (point,
  // tight set and subset), the two strategies and their JSON record.
  const double equilibria = std::min(p, q) * (k * (2.0 * kDouble + kJsonEntry) +
                                              2.0 * (kDouble * std::max(m, n) + 8.0 * k) +
                                              kVertexOverhead);
  return {{vertices, "for the vertices of the best-response polytopes (at most " + CountText(p) +
                         " and " + CountText(q) + " bases visited)"},
          {equilibria, "for up to " + CountText(std::min(p, q)) + " equilibria and their record"}};
}

MemoryPlan CommitmentMemory(int m, int n) {
  const double md = m, nd = n, mn = md * nd, rows = nd - 1.0 + md;
  // Twice what is counted here: the solver's own copies of the rows and its
  // workspace (measured: 2.7 MB above gig's own at 100×100 with CSDP, 1.5 MB counted).
  constexpr double kSolverCopies = 2.0;
  return {{kSolverCopies * (kDouble * 4.0 * mn + kTriplet * rows * md + kDouble * md * md * 3.0 +
                            kDouble * 4.0 * rows * md),
           "for a commitment LP of " + CountText(md) + " variables and " + CountText(rows) +
               " inequalities (the pair game, the LP's rows, the solver's Schur complement, "
               "the polishing's dense rows and SVD)",
           /*transient=*/true}};
}

}  // namespace gig::finite
