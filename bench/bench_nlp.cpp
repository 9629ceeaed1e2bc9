// Benchmarks of the nonlinear programs solved by Ipopt:
//  BM_IpoptFirmAlone     a Cournot firm's best response (1 variable)
//  BM_IpoptLeader        a Stackelberg leader's best response, one branch
//                        (2 variables, the follower's first-order condition)
//  BM_IpoptRestoration   exact feasibility restoration of 4 crowded robots
//                        (8 variables, 10 distance and 4 move-limit constraints)
//  BM_MarketsLeadersRun  the whole run of examples/markets/leaders.yaml through
//                        the registry and plugins, without writing
#include <benchmark/benchmark.h>

#include "gig/markets/firm_program.h"
#include "gig/config.h"
#include "gig/mas/restoration.h"
#include "gig/mas/weight_function.h"
#include "gig/registry.h"
#include "gig/runner.h"
#include "ipopt_solver.h"

namespace {

using namespace gig;

markets::MarketModel Market() {
  markets::MarketModel m;
  m.a = 30;
  m.b = 1.5;
  m.firms = {{"A", 3, 0}, {"B", 5, 0}, {"C", 4, 0}};
  return m;
}

void BM_IpoptFirmAlone(benchmark::State& st) {
  const markets::MarketModel m = Market();
  const markets::MarketState s({1.0, 2.0, 3.0});
  IpoptSolver ipopt;
  for (auto _ : st) {
    NonlinearResult r = AsNonlinear(ipopt).Solve(markets::FirmProgram(m, s, 0));
    if (!IsUsable(r.status)) st.SkipWithError(r.solver_message.c_str());
    benchmark::DoNotOptimize(r.y);
  }
}

void BM_IpoptLeader(benchmark::State& st) {
  const markets::MarketModel m = Market();
  const markets::MarketState s({0.0, 0.0, 3.0});
  IpoptSolver ipopt;
  for (auto _ : st) {
    NonlinearResult r = AsNonlinear(ipopt).Solve(markets::FirmProgram(m, s, 0, 1));
    if (!IsUsable(r.status)) st.SkipWithError(r.solver_message.c_str());
    benchmark::DoNotOptimize(r.y);
  }
}

struct ConstantWeight : mas::WeightFunction {
  double Value(double) const override { return 1.0; }
  double Derivative(double) const override { return 0.0; }
};

void BM_IpoptRestoration(benchmark::State& st) {
  mas::Layer layer{"ugv", 0.0, 1.0, {0, 1, 2, 3}};
  Eigen::MatrixXd x(4, 3);
  x << 0, 0, 0, 0.4, 0.1, 0, 0.1, 0.5, 0, 0.7, 0.6, 0;
  const mas::Model model({layer}, {"ugv.1", "ugv.2", "ugv.3", "ugv.4"}, x, {}, 1.0,
                         std::make_shared<ConstantWeight>());
  IpoptSolver ipopt;
  for (auto _ : st) {
    mas::Restoration r = mas::Restore({&model, x, {0, 1, 2, 3}, 1.0}, ipopt);
    if (!IsUsable(r.solve.status)) st.SkipWithError(r.solve.solver_message.c_str());
    benchmark::DoNotOptimize(r.displacement);
  }
}

void BM_MarketsLeadersRun(benchmark::State& st) {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  const Document doc =
      LoadDocumentFile(std::string(GIG_SOURCE_DIR) + "/examples/markets/leaders.yaml");
  for (auto _ : st) {
    RunReport r = RunDocument(*registry, doc, RunOptions{});
    benchmark::DoNotOptimize(r.outcome.steps);
  }
}

}  // namespace

BENCHMARK(BM_IpoptFirmAlone)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptLeader)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptRestoration)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MarketsLeadersRun)->Unit(benchmark::kMillisecond);
