// Finite games (docs/finite.md): the brute-force enumeration of extreme
// equilibria grows like C(2n, n) per polytope; Lemke–Howson from all labels
// is polynomial per pivot. Random integer games with payoffs in [0, 4]
// (often degenerate).
#include <benchmark/benchmark.h>

#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/lemke_howson.h"

namespace {

void BM_EnumerateExtremeEquilibria(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const gig::finite::NormalFormGame g = gig::finite::RandomIntegerGame({n, n}, 0, 4, 1);
  const Eigen::MatrixXd a = g.RowPayoffs(), b = g.ColumnPayoffs();
  for (auto _ : state) benchmark::DoNotOptimize(gig::finite::EnumerateExtremeEquilibria(a, b));
}
BENCHMARK(BM_EnumerateExtremeEquilibria)->DenseRange(4, 10, 2)->Unit(benchmark::kMillisecond);

void BM_LemkeHowsonAllLabels(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const gig::finite::NormalFormGame g = gig::finite::RandomIntegerGame({n, n}, 0, 4, 1);
  const Eigen::MatrixXd a = g.RowPayoffs(), b = g.ColumnPayoffs();
  for (auto _ : state) benchmark::DoNotOptimize(gig::finite::LemkeHowsonAllLabels(a, b));
}
BENCHMARK(BM_LemkeHowsonAllLabels)->Arg(8)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
