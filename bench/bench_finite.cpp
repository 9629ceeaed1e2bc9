// Finite games (docs/finite.md, docs/performance.md "Finite games: all
// equilibria against lrsnash"): every extreme equilibrium by lexicographic
// pivoting, against the brute force over constraint subsets (which grows
// like C(2n, n) per polytope); Lemke–Howson from all labels is polynomial
// per pivot. Random integer games, payoffs in [1, 9] (gig's generator's
// default: often degenerate) or [−1000, 1000] (rarely).
#include <benchmark/benchmark.h>

#include <numeric>

#include "gig/finite/best_response_polytope.h"
#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/lemke_howson.h"
#include "gig/finite/pivoting_vertices.h"

namespace {

gig::finite::NormalFormGame Game(const benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int range = static_cast<int>(state.range(1));
  return range == 9 ? gig::finite::RandomIntegerGame({n, n}, 1, 9, 3)
                    : gig::finite::RandomIntegerGame({n, n}, -range, range, 3);
}

// Counters: the vertices of P and the bases visited for them.
void CountVertices(benchmark::State& state, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  const gig::finite::BestResponsePolytopes bp = gig::finite::MakeBestResponsePolytopes(a, b);
  std::vector<int> labels(m + n);
  std::iota(labels.begin(), labels.end(), 0);
  const gig::finite::PivotedVertices p =
      gig::finite::EnumerateVerticesByPivoting(bp.p_matrix.bottomRows(n), labels, m + n);
  state.counters["P_vertices"] = static_cast<double>(p.labels.size());
  state.counters["P_bases"] = static_cast<double>(p.bases);
}

// Every extreme equilibrium of `g`, timed; counters: how many, and CountVertices'.
void EnumerateEquilibria(benchmark::State& state, const gig::finite::NormalFormGame& g) {
  const Eigen::MatrixXd a = g.RowPayoffs(), b = g.ColumnPayoffs();
  std::size_t found = 0;
  for (auto _ : state) {
    const auto e = gig::finite::EnumerateExtremeEquilibria(a, b);
    found = e.size();
    benchmark::DoNotOptimize(e.data());
  }
  state.counters["equilibria"] = static_cast<double>(found);
  CountVertices(state, a, b);
}

void BM_EnumerateExtremeEquilibria(benchmark::State& state) { EnumerateEquilibria(state, Game(state)); }
BENCHMARK(BM_EnumerateExtremeEquilibria)
    ->ArgsProduct({{4, 6, 8, 10, 12, 14}, {9, 1000}})
    ->Unit(benchmark::kMillisecond);

// The most degenerate 10×10 game of bench/finite_vs_lrsnash.py: payoffs in
// [0, 1], seed 5 (81 equilibria; many bases per vertex).
void BM_EnumerateExtremeEquilibriaZeroOne(benchmark::State& state) {
  EnumerateEquilibria(state, gig::finite::RandomIntegerGame({10, 10}, 0, 1, 5));
}
BENCHMARK(BM_EnumerateExtremeEquilibriaZeroOne)->Unit(benchmark::kMillisecond);

void BM_EnumerateExtremeEquilibriaBySubsets(benchmark::State& state) {
  const gig::finite::NormalFormGame g = Game(state);
  const Eigen::MatrixXd a = g.RowPayoffs(), b = g.ColumnPayoffs();
  for (auto _ : state)
    benchmark::DoNotOptimize(gig::finite::EnumerateExtremeEquilibriaBySubsets(a, b).data());
}
BENCHMARK(BM_EnumerateExtremeEquilibriaBySubsets)
    ->ArgsProduct({{4, 6, 8, 10}, {9}})
    ->Unit(benchmark::kMillisecond);

void BM_LemkeHowsonAllLabels(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const gig::finite::NormalFormGame g = gig::finite::RandomIntegerGame({n, n}, 0, 4, 1);
  const Eigen::MatrixXd a = g.RowPayoffs(), b = g.ColumnPayoffs();
  for (auto _ : state) benchmark::DoNotOptimize(gig::finite::LemkeHowsonAllLabels(a, b));
}
BENCHMARK(BM_LemkeHowsonAllLabels)->Arg(8)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
