// gig sweep's own cost per point, beside the run it makes (docs/performance.md,
// "Campaigns"). Case 1 cut to 5 steps, so that the run is short and the
// difference shows:
//  BM_RunDocument  the point as `gig run` runs it in-process: compose, run,
//                  write run.json and steps.csv into its folder
//  BM_SweepPoint   the same point through the sweep: its document made from
//                  the base config and the axis value, RunDocument, the
//                  point's record (point.json), the row kept for sweep.csv
//  BM_CheckPoint   the check of one point before the sweep starts (compose, no solve)
//  BM_ReadPoint    finding at start that a point is finished (read run.json, pair, hash)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "gig/config.h"
#include "gig/registry.h"
#include "gig/runner.h"
#include "point_run.h"
#include "sweep_plan.h"
#include "sweep_table.h"

namespace {

using namespace gig;
namespace fs = std::filesystem;

const Registry& Plugins() {
  static Registry* r = [] {
    auto* reg = new Registry();
    reg->Discover();
    return reg;
  }();
  return *r;
}

std::string Work() {
  static const std::string dir = [] {
    const fs::path p = fs::temp_directory_path() / ("gig-bench-sweep-" + std::to_string(::getpid()));
    fs::create_directories(p);
    std::ofstream(p / "s.yaml") << "config: " << GIG_SOURCE_DIR << "/examples/paper/case1.yaml\n"
                                << "set:\n  game.schedule.max_steps: [5]\n";
    return p.string();
  }();
  return dir;
}

const sweep::SweepPlan& Plan() {
  static const sweep::SweepPlan plan = sweep::MakePlan(sweep::LoadSweepFile(Work() + "/s.yaml"));
  return plan;
}

void BM_RunDocument(benchmark::State& state) {
  Document doc = LoadDocumentFile(std::string(GIG_SOURCE_DIR) + "/examples/paper/case1.yaml");
  ApplyOverride(doc, "game.schedule.max_steps=5");
  RunOptions options;
  options.output_dir = Work() + "/run";
  options.on_note = [](const std::string&) {};
  for (auto _ : state) benchmark::DoNotOptimize(RunDocument(Plugins(), doc, options));
}
BENCHMARK(BM_RunDocument)->Unit(benchmark::kMillisecond)->Iterations(100)->Repetitions(3)->ReportAggregatesOnly();

void BM_SweepPoint(benchmark::State& state) {
  const sweep::PointMaker maker(Plan(), Plugins());
  const auto checked = sweep::CheckPoints(Plan(), maker, Plugins());
  sweep::SweepLedger ledger(Plan(), Work(), {sweep::EmptyRow(Plan().points[0], "pending", checked[0].config_hash)},
                            checked);
  for (auto _ : state) {
    int stopped = 0;
    Json row = sweep::RunPoint(Plugins(), maker, Plan().points[0], checked[0].config_hash, Work(), nullptr, stopped);
    ledger.Record(std::move(row));
  }
}
BENCHMARK(BM_SweepPoint)->Unit(benchmark::kMillisecond)->Iterations(100)->Repetitions(3)->ReportAggregatesOnly();

void BM_CheckPoint(benchmark::State& state) {
  const sweep::PointMaker maker(Plan(), Plugins());
  for (auto _ : state) benchmark::DoNotOptimize(sweep::CheckPoints(Plan(), maker, Plugins()));
}
BENCHMARK(BM_CheckPoint)->Unit(benchmark::kMillisecond)->Iterations(200)->Repetitions(3)->ReportAggregatesOnly();

void BM_ReadPoint(benchmark::State& state) {
  const sweep::PointMaker maker(Plan(), Plugins());
  const auto checked = sweep::CheckPoints(Plan(), maker, Plugins());
  int stopped = 0;
  sweep::RunPoint(Plugins(), maker, Plan().points[0], checked[0].config_hash, Work(), nullptr, stopped);
  for (auto _ : state) {
    Json row = sweep::ReadPoint(Work(), Plan().points[0], checked[0].config_hash);
    if (row["status"] != "step-limit") state.SkipWithError("the point should be finished");
  }
}
BENCHMARK(BM_ReadPoint)->Unit(benchmark::kMillisecond)->Iterations(200)->Repetitions(3)->ReportAggregatesOnly();

// What rank 0 does per point of an MPI sweep: parse the row a worker sent,
// keep it (sweep.csv is rewritten at most once a second, not here).
void BM_CoordinatorRow(benchmark::State& state) {
  const sweep::PointMaker maker(Plan(), Plugins());
  const auto checked = sweep::CheckPoints(Plan(), maker, Plugins());
  int stopped = 0;
  const std::string text =
      sweep::RunPoint(Plugins(), maker, Plan().points[0], checked[0].config_hash, Work(), nullptr, stopped).dump();
  sweep::SweepLedger ledger(Plan(), Work(), {sweep::EmptyRow(Plan().points[0], "pending", checked[0].config_hash)},
                            checked, std::chrono::hours(1));
  for (auto _ : state) ledger.Record(Json::parse(text));
}
BENCHMARK(BM_CoordinatorRow)->Unit(benchmark::kMicrosecond)->Repetitions(3)->ReportAggregatesOnly();

}  // namespace
