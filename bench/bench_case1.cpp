// Benchmarks of the paper's case 1:
//  BM_Case1Solve   one robust best-response solve (P2, the 6 UGVs, against all
//                  19 single-link attacks: build the SDP and solve it with CSDP)
//  BM_Case1SolveP1 the same for P1 (the UAV pair)
//  BM_Case1Run     a whole 70-step run from examples/paper/case1.yaml through the
//                  registry and plugins, as `gig run` does (without writing)
//  BM_ExactAttack  the exact worst single-link attack on the initial network
#include <benchmark/benchmark.h>

#include "gig/config.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/operator_program.h"
#include "gig/registry.h"
#include "gig/runner.h"
#include "gig/slot.h"
#include "jamming_exact.h"
#include "bench_registry.h"

namespace {

using namespace gig;

using bench::Plugins;

Document Case1() { return LoadDocumentFile(std::string(GIG_SOURCE_DIR) + "/examples/paper/case1.yaml"); }

std::shared_ptr<mas::MasGame> Case1Game() {
  Document doc = Case1();
  SlotSection model = ValidateSlot(Plugins(), kind::kGame, doc.root["model"], "model", doc.source, "game");
  return std::dynamic_pointer_cast<mas::MasGame>(CreateFromSlot<Game>(Plugins(), kind::kGame, model, nullptr));
}

// The first robust best response of `layer`'s player in case 1: formulation
// paper, every single-link attack anticipated. `game` must outlive it.
mas::OperatorProblem Case1Problem(const mas::MasGame& game, const std::string& layer) {
  const mas::Model& model = game.model();
  mas::ExactJammer jammer(game.shared_model(), 1, mas::TargetSet::kAll);
  mas::OperatorProblem pb;
  pb.model = &model;
  pb.positions = model.initial_positions();
  pb.controlled = model.layers()[model.FindLayer(layer)].robots;
  pb.max_move = 0.2;
  pb.formulation = mas::Formulation::kPaper;
  for (const auto& a : jammer.Actions(mas::MasState(pb.positions)))
    pb.attacks.push_back(dynamic_cast<const mas::LinkCut&>(*a).links());
  return pb;
}

void SolveFor(benchmark::State& st, const std::string& layer) {
  auto game = Case1Game();
  const mas::OperatorProblem pb = Case1Problem(*game, layer);
  Document doc = LoadDocumentString("solver: {plugin: csdp}", "<bench>");
  SlotSection slot = ValidateSlot(Plugins(), kind::kSolver, doc.root["solver"], "solver", doc.source);
  auto solver = CreateFromSlot<Solver>(Plugins(), kind::kSolver, slot, nullptr);
  for (auto _ : st) {
    mas::OperatorProgram built = mas::BuildOperatorProgram(pb);
    SolveResult r = AsConic(*solver).Solve(built.program);
    benchmark::DoNotOptimize(r.objective);
    if (r.status != SolveStatus::kOptimal) st.SkipWithError("solver did not reach optimal");
  }
  st.counters["lmi_blocks"] = static_cast<double>(pb.attacks.size());
}

// Building the SDP alone (no solve), to separate modelling from solver time.
void BM_Case1Build(benchmark::State& st) {
  auto game = Case1Game();
  const mas::OperatorProblem pb = Case1Problem(*game, "ugv");
  for (auto _ : st) benchmark::DoNotOptimize(mas::BuildOperatorProgram(pb).attack_blocks);
}
BENCHMARK(BM_Case1Build)->Unit(benchmark::kMicrosecond);

void BM_Case1Solve(benchmark::State& st) { SolveFor(st, "ugv"); }
void BM_Case1SolveP1(benchmark::State& st) { SolveFor(st, "uav"); }

void BM_Case1Run(benchmark::State& st) {
  Document doc = Case1();
  for (auto _ : st) {
    RunReport r = RunDocument(Plugins(), doc, RunOptions{});
    benchmark::DoNotOptimize(r.outcome.steps);
  }
}

void BM_ExactAttack(benchmark::State& st) {
  auto game = Case1Game();
  mas::ExactJammer jammer(game->shared_model(), 1, mas::TargetSet::kAll);
  mas::MasState s(game->model().initial_positions());
  for (auto _ : st) benchmark::DoNotOptimize(jammer.BestResponse(s).value);
}

BENCHMARK(BM_Case1Solve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Case1SolveP1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Case1Run)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactAttack)->Unit(benchmark::kMicrosecond);

}  // namespace
