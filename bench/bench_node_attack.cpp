// The robot and cost attackers' searches (attackers/node) at swarm scale, on
// the disk networks of bench_scale.cpp (scale_instances.h: 3 layers of N/3
// robots, seeded positions at least 0.6 apart within a layer, a link between
// robots at most 2.5 apart in 3-D, the default exponential-decay weight),
// every robot and every link attackable, at the start positions.
//   BM_NodeExact/N/ψ        node-exact's branch and bound (the goals:
//                           ψ = 2 on 200 robots ≤ 2 s, ψ = 1 on 1,000 ≤ 5 s;
//                           N = 201 and 1,002: whole layers of 67 and 334)
//   BM_NodeEnumerate/N/ψ    the same optimum by enumeration, for comparison
//   BM_NodeGreedy/N/ψ       node-greedy: one exact single removal per robot
//   BM_MixedExact/N/budget  mixed-exact, links cost 1 (cross-layer 1.5),
//                           robots 2, total budget as given
// Time is wall time, CPU the process's CPU time (one BLAS thread): the
// machine is shared, so the CPU time is the better measure of the work.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <sstream>

#include "mixed_search.h"
#include "robot_search.h"
#include "scale_instances.h"

namespace {

using namespace gig;

struct DiskNetwork {
  std::vector<mas::Link> links;
  Eigen::VectorXd weights;
  int robots = 0;
};

// The disk network of ScaleConfig(disk = true), built directly.
DiskNetwork MakeDisk(int n) {
  bench::ScaleInstance in;
  in.robots = n;
  in.layers = 3;
  in.disk = true;
  const auto pos = bench::ScalePositions(in);
  std::vector<bench::Point> all;
  std::vector<int> layer;
  for (int l = 0; l < in.layers; ++l)
    for (const auto& p : pos[static_cast<std::size_t>(l)]) {
      all.push_back(p);
      layer.push_back(l);
    }
  DiskNetwork d;
  d.robots = static_cast<int>(all.size());
  std::vector<double> w;
  const double rate = std::log(0.1) / (6.0 - 2.0);  // exponential-decay's defaults
  for (int i = 0; i < d.robots; ++i)
    for (int j = i + 1; j < d.robots; ++j) {
      const double dx = all[i].x - all[j].x, dy = all[i].y - all[j].y, dz = all[i].z - all[j].z;
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > 6.25) continue;
      d.links.push_back({i, j, layer[i] == layer[j] ? mas::LinkKind::kInLayer : mas::LinkKind::kCrossLayer,
                         false});
      w.push_back(std::exp(rate * (d2 - 2.0)));
    }
  d.weights = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  return d;
}

mas::AttackGraph GraphOf(const DiskNetwork& d) {
  mas::AttackGraph g;
  g.num_robots = d.robots;
  g.links = &d.links;
  g.weights = d.weights;
  for (int r = 0; r < d.robots; ++r) g.present.push_back(r);
  g.robot_candidates = g.present;
  for (int k = 0; k < static_cast<int>(d.links.size()); ++k) g.link_candidates.push_back(k);
  return g;
}

template <typename Result>
void Report(benchmark::State& st, const DiskNetwork& d, const Result& r) {
  st.counters["links"] = static_cast<double>(d.links.size());
  st.counters["eigen_solves"] = static_cast<double>(r.eigen_solves);
  st.counters["bound_evals"] = static_cast<double>(r.bound_evaluations);
  std::ostringstream label;
  label.precision(13);
  label << "value " << r.value;
  st.SetLabel(label.str());
}

void BM_NodeExact(benchmark::State& st) {
  const DiskNetwork d = MakeDisk(static_cast<int>(st.range(0)));
  const mas::AttackGraph g = GraphOf(d);
  mas::RemovalResult r;
  for (auto _ : st) {
    r = mas::ExactRobotRemoval(g, static_cast<int>(st.range(1)));
    benchmark::DoNotOptimize(r.value);
  }
  Report(st, d, r);
  st.counters["evaluated"] = static_cast<double>(r.subsets_evaluated);
  st.counters["pruned"] = static_cast<double>(r.subsets_pruned);
}

// The same optimum by enumerating every ψ-subset (same value and robots).
void BM_NodeEnumerate(benchmark::State& st) {
  const DiskNetwork d = MakeDisk(static_cast<int>(st.range(0)));
  const mas::AttackGraph g = GraphOf(d);
  mas::RemovalResult r;
  for (auto _ : st) {
    r = mas::ExactRobotRemoval(g, static_cast<int>(st.range(1)), mas::RemovalSearch::kEnumerate);
    benchmark::DoNotOptimize(r.value);
  }
  Report(st, d, r);
}

void BM_NodeGreedy(benchmark::State& st) {
  const DiskNetwork d = MakeDisk(static_cast<int>(st.range(0)));
  const mas::AttackGraph g = GraphOf(d);
  mas::RemovalResult r;
  for (auto _ : st) {
    r = mas::GreedyRobotRemoval(g, static_cast<int>(st.range(1)));
    benchmark::DoNotOptimize(r.value);
  }
  Report(st, d, r);
}

void BM_MixedExact(benchmark::State& st) {
  const DiskNetwork d = MakeDisk(static_cast<int>(st.range(0)));
  mas::CostedGraph g;
  g.graph = GraphOf(d);
  for (const auto& l : d.links) g.link_cost.push_back(l.kind == mas::LinkKind::kCrossLayer ? 1.5 : 1.0);
  g.robot_cost.assign(static_cast<std::size_t>(d.robots), 2.0);
  g.budget = static_cast<double>(st.range(1));
  mas::MixedResult r;
  for (auto _ : st) {
    r = mas::ExactMixedAttack(g);
    benchmark::DoNotOptimize(r.value);
  }
  Report(st, d, r);
  st.counters["evaluated"] = static_cast<double>(r.sets_evaluated);
}

BENCHMARK(BM_NodeExact)
    ->Args({30, 1})->Args({30, 2})->Args({30, 3})->Args({60, 2})->Args({60, 3})->Args({201, 1})->Args({201, 2})
    ->Args({1002, 1})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK(BM_NodeEnumerate)->Args({60, 2})->Args({201, 1})->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()->Iterations(1);
BENCHMARK(BM_NodeGreedy)->Args({201, 2})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MixedExact)->Args({30, 2})->Args({30, 3})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
