// The scaled instance: 3 layers of 10 robots (altitudes 0, 1.2, 2.4), links
// complete within and across layers (435), every link attackable, formulation
// linearized. One robust best response of the player of the lowest layer,
// composed from YAML through the registry as `gig run` does, with the
// stackelberg concept's scenario generation (the default) or full enumeration.
//   BM_ScaleScenarios/ψ     scenario generation, ψ = 1, 2
//   BM_ScaleEnumerate/1     every single-link attack at once (435 LMI blocks)
// Counters: alpha (the robust value, to compare implementations), blocks
// (LMI blocks of the last solve), rounds, follower eigen-solves.
//
// The goal rows and growth series on the seeded instances of
// scale_instances.h (one robust best response of the lowest layer's player):
//   BM_DiskPsi1/n           disk graph, 3 layers, ψ = 1 (goal: n = 200 ≤ 2 s)
//   BM_CompletePsi1/n       complete graph, 3 layers, ψ = 1 (goal: n = 150 ≤ 6 s)
//   BM_CompletePsi2/n       complete graph, 3 layers, ψ = 2 (goal: n = 60 ≤ 0.5 s)
//   BM_Step1000Disk         1,000 robots, 5 layers, disk (about 12 neighbours),
//                           ψ = 1: every player once plus the recorded attack
//                           (goal ≤ 60 s); /csdp with `solver: csdp`,
//                           /auto with `solver: auto` (the default: the
//                           subspace solver for its 1000-row blocks)
//   BM_Response1000Disk     each player's response on that instance against one
//                           dense eigvalsh of its Laplacian (goal ≤ 20×)
//   BM_AlphaAgainstCsdp/n   each player's response from the start of the n-robot
//                           instance (4 layers, disk), by the default solver and
//                           by CSDP on the whole programs: the largest relative
//                           difference of α (the contract: ≤ 1e-6 up to 600)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <sstream>

#include "gig/config.h"
#include "gig/engine.h"
#include "gig/heap_policy.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/registry.h"
#include "bench_registry.h"
#include "scale_instances.h"

namespace {

using namespace gig;

using bench::Plugins;

// gig's heap policy (gig/heap_policy.h), as `gig run` has it.
const bool kHeapPolicySet = (KeepLargeBlocksInTheHeap(), true);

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

// One robust best response of the first player on `in`.
void RespondScaled(benchmark::State& st, const bench::ScaleInstance& in) {
  int links = 0;
  const Document doc = LoadDocumentString(bench::ScaleConfig(in, &links), "<scaled>");
  Composition c = Compose(Plugins(), doc);
  const std::unique_ptr<State> start = c.game->InitialState();
  Response r;
  for (auto _ : st) {
    Composition fresh = Compose(Plugins(), doc);
    r = fresh.players[0].subgame->Respond(fresh.players[0], *start, *c.solver);
  }
  if (!IsUsable(r.solve.status)) st.SkipWithError(r.solve.solver_message.c_str());
  st.counters["alpha"] = r.value;
  st.counters["links"] = links;
  st.counters["blocks"] = r.details.value("attack_blocks", 0);
  st.counters["rounds"] = r.details.value("scenario_rounds", 1);
}

void BM_DiskPsi1(benchmark::State& st) {
  bench::ScaleInstance in;
  in.robots = static_cast<int>(st.range(0));
  in.disk = true;
  in.players_all = false;
  RespondScaled(st, in);
}

void BM_CompletePsi(benchmark::State& st, int budget) {
  bench::ScaleInstance in;
  in.robots = static_cast<int>(st.range(0));
  in.budget = budget;
  in.players_all = false;
  RespondScaled(st, in);
}
void BM_CompletePsi1(benchmark::State& st) { BM_CompletePsi(st, 1); }
void BM_CompletePsi2(benchmark::State& st) { BM_CompletePsi(st, 2); }

// One whole step of the 1,000-robot instance: every player once (in order,
// from the same start: the work of one sequential step) and the recorded
// exact attack.
void BM_Step1000Disk(benchmark::State& st, const char* solver) {
  bench::ScaleInstance in;
  in.solver = solver;
  in.robots = 1000;
  in.layers = 5;
  in.disk = true;
  in.disk_density = 0.3;
  int links = 0;
  const Document doc = LoadDocumentString(bench::ScaleConfig(in, &links), "<scaled>");
  const std::unique_ptr<State> start = Compose(Plugins(), doc).game->InitialState();
  double worst = 0.0;
  for (auto _ : st) {
    Composition c = Compose(Plugins(), doc);
    for (PlayerNode& node : c.players) {
      const Response r = node.subgame->Respond(node, *start, *c.solver);
      if (!IsUsable(r.solve.status)) st.SkipWithError(r.solve.solver_message.c_str());
    }
    worst = c.assessor->BestResponse(*start).value;
  }
  st.counters["links"] = links;
  st.counters["lambda2_attacked"] = worst;
}
// Each player's robust best response at 1,000 robots (as BM_Step1000Disk,
// default solver) against one dense eigvalsh of the start's Laplacian (LAPACK
// dsyevd, values only: mas::AlgebraicConnectivity), the goal's unit (≤ 20×).
// Counters, in seconds: the slowest and fastest player's solves (the
// Response's solve time: its scenario rounds' programs) and whole responses
// (the follower's exact attacks too), the eigvalsh (the fastest of 5), and
// the ratios of the slowest to it.
void BM_Response1000Disk(benchmark::State& st) {
  bench::ScaleInstance in;
  in.robots = 1000;
  in.layers = 5;
  in.disk = true;
  in.disk_density = 0.3;
  const Document doc = LoadDocumentString(bench::ScaleConfig(in, nullptr), "<scaled>");
  const Composition first = Compose(Plugins(), doc);
  const std::unique_ptr<State> start = first.game->InitialState();
  const auto* game = dynamic_cast<const mas::MasGame*>(first.game.get());
  if (!game) return st.SkipWithError("not a mas-connectivity game");
  const Eigen::MatrixXd laplacian = mas::Laplacian(
      game->model().num_robots(), game->model().links(),
      mas::LinkWeights(game->model(), game->model().initial_positions()));
  using Clock = std::chrono::steady_clock;
  double eigvalsh = 1e300;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(mas::AlgebraicConnectivity(laplacian));
    eigvalsh = std::min(eigvalsh, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  double solve_max = 0.0, solve_min = 1e300, response_max = 0.0, response_min = 1e300;
  for (auto _ : st) {
    Composition c = Compose(Plugins(), doc);
    for (PlayerNode& node : c.players) {
      const auto t0 = Clock::now();
      const Response r = node.subgame->Respond(node, *start, *c.solver);
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      if (!IsUsable(r.solve.status)) st.SkipWithError(r.solve.solver_message.c_str());
      solve_max = std::max(solve_max, r.solve.seconds);
      solve_min = std::min(solve_min, r.solve.seconds);
      response_max = std::max(response_max, wall);
      response_min = std::min(response_min, wall);
    }
  }
  st.counters["solve_max_s"] = solve_max;
  st.counters["solve_min_s"] = solve_min;
  st.counters["response_max_s"] = response_max;
  st.counters["response_min_s"] = response_min;
  st.counters["eigvalsh_s"] = eigvalsh;
  st.counters["solve_ratio"] = solve_max / eigvalsh;
  st.counters["response_ratio"] = response_max / eigvalsh;
}

// Each player's response from the same start (so each solves the same
// programs, unlike a sequential step, where a player sees the moves before
// it) by the default solver and by CSDP. The scenario rounds could anticipate
// other cuts if the moves differ; the counter `same_cuts` says whether they
// ended at the same follower value to 1e-6.
void BM_AlphaAgainstCsdp(benchmark::State& st) {
  bench::ScaleInstance in;
  in.robots = static_cast<int>(st.range(0));
  in.layers = 4;
  in.disk = true;
  in.disk_density = 0.3;
  const Document ours = LoadDocumentString(bench::ScaleConfig(in, nullptr), "<scaled>");
  in.solver = "csdp";
  const Document whole = LoadDocumentString(bench::ScaleConfig(in, nullptr), "<scaled>");
  const std::unique_ptr<State> start = Compose(Plugins(), ours).game->InitialState();
  double worst = 0.0, seconds = 0.0, csdp_seconds = 0.0;
  bool same_cuts = true;
  for (auto _ : st) {
    Composition a = Compose(Plugins(), ours), b = Compose(Plugins(), whole);
    for (size_t p = 0; p < a.players.size(); ++p) {
      const Response ra = a.players[p].subgame->Respond(a.players[p], *start, *a.solver);
      const Response rb = b.players[p].subgame->Respond(b.players[p], *start, *b.solver);
      if (!IsUsable(ra.solve.status)) st.SkipWithError(ra.solve.solver_message.c_str());
      if (!IsUsable(rb.solve.status)) st.SkipWithError(rb.solve.solver_message.c_str());
      worst = std::max(worst, std::abs(ra.value - rb.value) / std::abs(rb.value));
      const double fa = ra.details.value("follower_value", 0.0), fb = rb.details.value("follower_value", 0.0);
      same_cuts = same_cuts && std::abs(fa - fb) <= 1e-6 * std::abs(fb);
      seconds += ra.solve.seconds;
      csdp_seconds += rb.solve.seconds;
    }
  }
  st.counters["alpha_rel_diff_max"] = worst;
  st.counters["same_cuts"] = same_cuts ? 1 : 0;
  st.counters["solves_s"] = seconds;
  st.counters["csdp_solves_s"] = csdp_seconds;
}

void BM_Step1000Disk_csdp(benchmark::State& st) { BM_Step1000Disk(st, "csdp"); }
void BM_Step1000Disk_auto(benchmark::State& st) { BM_Step1000Disk(st, "auto"); }

BENCHMARK(BM_DiskPsi1)->Arg(60)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_CompletePsi1)->Arg(30)->Arg(60)->Arg(100)->Arg(150)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_CompletePsi2)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Step1000Disk_auto)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Response1000Disk)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Step1000Disk_csdp)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AlphaAgainstCsdp)->Arg(400)->Arg(600)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK(BM_ScaleScenarios)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ScaleEnumerate)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
