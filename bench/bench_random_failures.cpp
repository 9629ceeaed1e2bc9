// random-failures (attackers/random_failures) on the paper's case 1 (8
// robots, 19 links that may fail: all but the protected one), at the start:
//   BM_RandomFailuresExact/m      every pattern of m links (the first m of
//                                 the 19), p = 0.1: 2^m λ₂ solves
//   BM_RandomFailuresMonteCarlo/N N draws over all 19 links, p = 0.1 (a
//                                 pattern drawn again is not re-solved)
//   BM_RandomFailuresRobots       every pattern of case 1's 8 robots, p = 0.1
// CPU is the process's CPU time: the machine is shared.
#include <benchmark/benchmark.h>

#include <ctime>

#include "bench_registry.h"
#include "gig/config.h"
#include "gig/mas/mas_game.h"
#include "gig/slot.h"
#include "random_failures.h"

namespace {

using namespace gig;

std::shared_ptr<mas::MasGame> Case1Game() {
  Document doc = LoadDocumentFile(std::string(GIG_SOURCE_DIR) + "/examples/paper/case1.yaml");
  SlotSection model =
      ValidateSlot(bench::Plugins(), kind::kGame, doc.root["model"], "model", doc.source, "game");
  return std::dynamic_pointer_cast<mas::MasGame>(
      CreateFromSlot<Game>(bench::Plugins(), kind::kGame, model, nullptr));
}

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void Run(benchmark::State& st, const mas::RandomFailuresOptions& o) {
  auto game = Case1Game();
  const mas::RandomFailures follower(game->shared_model(), o);
  const mas::MasState state(game->model().initial_positions());
  long solves = 0;
  const double cpu0 = CpuSeconds();
  for (auto _ : st) {
    const FollowerResponse r = follower.BestResponse(state);
    benchmark::DoNotOptimize(r.value);
    solves = r.evaluations;
  }
  st.counters["eigen_solves"] = static_cast<double>(solves);
  st.counters["cpu_s_per_response"] = (CpuSeconds() - cpu0) / static_cast<double>(st.iterations());
}

std::vector<int> UnprotectedLinks(const mas::Model& m) {
  std::vector<int> out;
  for (std::size_t k = 0; k < m.links().size(); ++k)
    if (!m.links()[k].is_protected) out.push_back(static_cast<int>(k));
  return out;
}

void BM_RandomFailuresExact(benchmark::State& st) {
  auto game = Case1Game();
  std::vector<int> links = UnprotectedLinks(game->model());
  links.resize(static_cast<std::size_t>(st.range(0)));
  mas::RandomFailuresOptions o;
  o.p = 0.1;
  o.targets.links = mas::TargetSpec::List(links);
  o.exact_up_to = 24;
  Run(st, o);
}
BENCHMARK(BM_RandomFailuresExact)->Arg(8)->Arg(12)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_RandomFailuresMonteCarlo(benchmark::State& st) {
  mas::RandomFailuresOptions o;
  o.p = 0.1;
  o.exact_up_to = 0;
  o.samples = static_cast<int>(st.range(0));
  Run(st, o);
}
BENCHMARK(BM_RandomFailuresMonteCarlo)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_RandomFailuresRobots(benchmark::State& st) {
  auto game = Case1Game();
  mas::RandomFailuresOptions o;
  o.p = 0.1;
  o.targets.of = mas::FailingItems::kRobots;
  o.targets.robot_may_fail.assign(static_cast<std::size_t>(game->model().num_robots()), true);
  Run(st, o);
}
BENCHMARK(BM_RandomFailuresRobots)->Unit(benchmark::kMillisecond);

}  // namespace
