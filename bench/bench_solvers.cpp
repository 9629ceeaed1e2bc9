// CSDP against SDPA (and "auto") on the operator programs of scaled N-layer
// instances: 3 layers of k robots at altitudes 0, 1.2 and 2.4, complete
// graphs within and across layers, the first layer's operator moving its k
// robots (formulation linearized, max_move 0.2). Each program is built with
// BuildOperatorProgram as the mas-operator player builds it.
//  BM_AllAttacks/<solver>/k   every single-link attack anticipated (what
//                             jamming-exact with budget 1 hands the player):
//                             C(3k, 2) LMI blocks of side 3k − 1
//  BM_OneBlock/<solver>/k     no attack anticipated: one LMI block of side
//                             3k − 1, to see the block size alone
// Both also run with "auto", to check that it follows the faster solver.
// Counters: block (largest LMI side), blocks, vars, iters, and max_diff, the
// largest difference between this solver's optimum α and the other solvers'
// (solved once each outside the timing). CPU time is the process's (SDPA
// computes in a worker thread even when told to use one thread); on a shared
// machine it is the fair measure, wall time is not.
// The robots sit on a jittered square grid (spacing 1.2) so that the weights
// stay away from zero (c2 = 30): these are timing instances, not the paper's.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gig/config.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/operator_program.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "gig/solver.h"
#include "jamming_exact.h"
#include "bench_registry.h"

namespace {

using namespace gig;

using bench::Plugins;

std::shared_ptr<Solver> MakeSolver(const std::string& name) {
  Document doc = LoadDocumentString("solver: {plugin: " + name + "}", "<bench>");
  SlotSection slot = ValidateSlot(Plugins(), kind::kSolver, doc.root["solver"], "solver", doc.source);
  return CreateFromSlot<Solver>(Plugins(), kind::kSolver, slot, nullptr);
}

// The YAML model of 3 layers of k robots.
std::string ScaledModel(int k) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(k))));
  std::ostringstream y;
  y << "model:\n  game: mas-connectivity\n"
    << "  weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 30.0}\n  layers:\n";
  const double altitudes[3] = {0.0, 1.2, 2.4};
  for (int layer = 0; layer < 3; ++layer) {
    y << "    - {name: l" << layer << ", altitude: " << altitudes[layer]
      << ", min_distance: 1.0, links: complete, robots: [";
    for (int i = 0; i < k; ++i) {
      const double jx = 0.05 * std::sin(7.0 * i + 3.0 * layer);
      const double jy = 0.05 * std::cos(5.0 * i + 2.0 * layer);
      y << (i ? ", " : "") << "[" << 1.2 * (i % side) + 0.4 * layer + jx << ", "
        << 1.2 * (i / side) + 0.3 * layer + jy << "]";
    }
    y << "]}\n";
  }
  y << "  cross_layer: {links: complete, min_distance: 1.2}\n";
  return y.str();
}

struct Instance {
  std::shared_ptr<mas::MasGame> game;  // owns the model the problem points to
  mas::OperatorProgram built;
  std::map<std::string, double> optimum;  // α per solver
};

const Instance& Scaled(int k, bool all_attacks) {
  static std::map<std::pair<int, bool>, Instance> cache;
  auto found = cache.find({k, all_attacks});
  if (found != cache.end()) return found->second;
  Instance in;
  Document doc = LoadDocumentString(ScaledModel(k), "<bench>");
  SlotSection model = ValidateSlot(Plugins(), kind::kGame, doc.root["model"], "model", doc.source, "game");
  in.game = std::dynamic_pointer_cast<mas::MasGame>(CreateFromSlot<Game>(Plugins(), kind::kGame, model, nullptr));
  const mas::Model& m = in.game->model();
  mas::OperatorProblem pb;
  pb.model = &m;
  pb.positions = m.initial_positions();
  pb.controlled = m.layers()[m.FindLayer("l0")].robots;
  pb.max_move = 0.2;
  pb.formulation = mas::Formulation::kLinearized;
  if (all_attacks) {
    mas::ExactJammer jammer(in.game->shared_model(), 1, mas::TargetSet::kAll);
    for (const auto& a : jammer.Actions(mas::MasState(pb.positions)))
      pb.attacks.push_back(dynamic_cast<const mas::LinkCut&>(*a).links());
  }
  in.built = mas::BuildOperatorProgram(pb);
  for (const char* name : {"csdp", "sdpa"}) {
    const SolveResult r = AsConic(*MakeSolver(name)).Solve(in.built.program);
    in.optimum[name] = IsUsable(r.status) ? r.objective : std::nan("");
  }
  return cache.emplace(std::make_pair(k, all_attacks), std::move(in)).first->second;
}

void Solve(benchmark::State& st, const std::string& solver_name, bool all_attacks) {
  const int k = static_cast<int>(st.range(0));
  const Instance& in = Scaled(k, all_attacks);
  auto solver = MakeSolver(solver_name);
  SolveResult r;
  for (auto _ : st) {
    // (A virtual call into a plugin: it cannot be optimised away. Not
    // DoNotOptimize(r.objective): this libbenchmark's "+r" constraint can
    // leave a double that is read afterwards clobbered.)
    r = AsConic(*solver).Solve(in.built.program);
  }
  if (!IsUsable(r.status)) {
    st.SkipWithError((solver_name + ": " + ToString(r.status) + " " + r.solver_message).c_str());
    return;
  }
  double diff = 0.0;
  for (const auto& [name, alpha] : in.optimum) diff = std::max(diff, std::abs(alpha - r.objective));
  int largest = 0;
  for (const auto& lmi : in.built.program.lmis()) largest = std::max(largest, static_cast<int>(lmi.constant.rows()));
  st.counters["block"] = largest;
  st.counters["blocks"] = static_cast<double>(in.built.program.lmis().size());
  st.counters["vars"] = in.built.program.num_variables();
  st.counters["iters"] = r.iterations;
  st.counters["max_diff"] = diff;
}

void BM_AllAttacks(benchmark::State& st, const char* solver) { Solve(st, solver, true); }
void BM_OneBlock(benchmark::State& st, const char* solver) { Solve(st, solver, false); }

BENCHMARK_CAPTURE(BM_AllAttacks, csdp, "csdp")->DenseRange(3, 10)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AllAttacks, sdpa, "sdpa")->DenseRange(3, 10)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AllAttacks, auto, "auto")->DenseRange(3, 7)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OneBlock, csdp, "csdp")->DenseRange(3, 33, 3)->Arg(4)->Arg(5)->Arg(7)->Arg(8)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OneBlock, sdpa, "sdpa")->DenseRange(3, 33, 3)->Arg(4)->Arg(5)->Arg(7)->Arg(8)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OneBlock, auto, "auto")->DenseRange(3, 33, 3)->Arg(4)->Arg(5)->Arg(7)->Arg(8)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace
