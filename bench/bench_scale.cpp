// The scaled instance: 3 layers of 10 robots (altitudes 0, 1.2, 2.4), links
// complete within and across layers (435), every link attackable, formulation
// linearized. One robust best response of the player of the lowest layer,
// composed from YAML through the registry as `gig run` does, with the
// stackelberg concept's scenario generation (the default) or full enumeration.
//   BM_ScaleScenarios/ψ     scenario generation, ψ = 1, 2
//   BM_ScaleEnumerate/1     every single-link attack at once (435 LMI blocks)
// Counters: alpha (the robust value, to compare implementations), blocks
// (LMI blocks of the last solve), rounds, follower eigen-solves.
#include <benchmark/benchmark.h>

#include <random>
#include <sstream>

#include "gig/config.h"
#include "gig/engine.h"
#include "gig/registry.h"
#include "bench_registry.h"

namespace {

using namespace gig;

using bench::Plugins;

// Seeded positions in a 4 × 3 box, at least 0.6 apart within a layer.
std::string LayerRobots(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(0.0, 4.0), y(0.0, 3.0);
  std::vector<std::pair<double, double>> pts;
  while (pts.size() < 10) {
    const double a = x(rng), b = y(rng);
    bool ok = true;
    for (auto [p, q] : pts) ok = ok && (p - a) * (p - a) + (q - b) * (q - b) >= 0.36;
    if (ok) pts.emplace_back(a, b);
  }
  std::ostringstream out;
  out << "[";
  for (size_t k = 0; k < pts.size(); ++k) out << (k ? ", " : "") << "[" << pts[k].first << ", " << pts[k].second << "]";
  out << "]";
  return out.str();
}

std::string ScaledConfig(int budget, const std::string& anticipation) {
  std::mt19937 rng(2026);
  std::ostringstream c;
  c << "model:\n  game: mas-connectivity\n  weight: {plugin: exponential-decay}\n  layers:\n";
  const char* names[] = {"ground", "low", "high"};
  for (int l = 0; l < 3; ++l)
    c << "    - {name: " << names[l] << ", altitude: " << 1.2 * l
      << ", min_distance: 0.5, links: complete, robots: " << LayerRobots(rng) << "}\n";
  c << "  cross_layer: {links: complete, min_distance: 0.5}\n"
    << "game:\n  concept: nash\n  players:\n"
    << "    - name: P\n      plugin: mas-operator\n      controls: [ground]\n"
    << "      formulation: linearized\n      anticipates:\n        concept: stackelberg\n"
    << "        anticipation: " << anticipation << "\n"
    << "        follower: {plugin: jamming-exact, budget: " << budget << "}\n";
  return c.str();
}

void RespondOnce(benchmark::State& st, const std::string& anticipation) {
  const int budget = static_cast<int>(st.range(0));
  const Document doc = LoadDocumentString(ScaledConfig(budget, anticipation), "<scaled>");
  Composition c = Compose(Plugins(), doc);
  const std::unique_ptr<State> start = c.game->InitialState();
  Response r;
  for (auto _ : st) {
    // A fresh concept object per response: no warm start from a previous one.
    Composition fresh = Compose(Plugins(), doc);
    r = fresh.players[0].subgame->Respond(fresh.players[0], *start, *c.solver);
  }
  if (!IsUsable(r.solve.status)) st.SkipWithError(r.solve.solver_message.c_str());
  st.counters["alpha"] = r.value;
  st.counters["blocks"] = r.details.value("attack_blocks", 0);
  st.counters["rounds"] = r.details.value("scenario_rounds", 1);
  st.counters["follower_evals"] = r.details.value("follower_evaluations", 0L);
}

void BM_ScaleScenarios(benchmark::State& st) { RespondOnce(st, "scenarios"); }
void BM_ScaleEnumerate(benchmark::State& st) { RespondOnce(st, "enumerate"); }

BENCHMARK(BM_ScaleScenarios)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ScaleEnumerate)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
