// The exact jamming attacker and the eigen-solves behind it at swarm scale.
// Instances: 3 layers of N/3 robots (altitudes 0, 1.2, 2.4), seeded random
// positions in a box of area ∝ N (at least 0.6 apart within a layer), the
// default exponential-decay weight, links complete (disk = 0) or between
// robots at most 2.5 apart (disk = 1), every link attackable.
//   BM_NodeSpectrum/n             one branch-and-bound node's spectrum on 1⊥
//                                 (every eigenpair) of a complete n-robot Laplacian
//   BM_Lambda2Dense/n/disk        λ₂ and a Fiedler vector, dense solver
//   BM_Lambda2Lanczos/n/disk      the same by Lanczos (Spectra, shift-invert)
//   BM_ExactAttack/N/ψ/disk/r     one exact attack (branch and bound) at the
//                                 start positions
//   BM_ExactAttackScale/N/L/ψ/r   the same on gig_scale_config N L disk ψ all 0.3
//                                 (last argument of both: 1 with the resolvent
//                                 of docs/model.md §1a bound 5, 0 without)
//   BM_RobustResponse/N/ψ/disk    one robust best response of the first
//                                 layer's player (linearized, scenario
//                                 generation, CSDP, jamming-exact follower),
//                                 with the follower's own time per response
#include <benchmark/benchmark.h>

#include <ctime>
#include <limits>
#include <random>
#include <sstream>

#include "bench_registry.h"
#include "cut_search.h"
#include "gig/attacker.h"
#include "gig/config.h"
#include "gig/engine.h"
#include "gig/heap_policy.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "scale_instances.h"
#include "spectral_bounds.h"
#if __has_include("gig/mas/sparse_spectrum.h")
#include "gig/mas/sparse_spectrum.h"
#define GIG_BENCH_HAS_LANCZOS 1
#endif

namespace {

// gig's heap policy (gig/heap_policy.h), as `gig run` has it.
const bool kHeapPolicySet = (gig::KeepLargeBlocksInTheHeap(), true);


using namespace gig;
using bench::Plugins;

struct Robot {
  int layer, number;  // number from 1 within the layer
  double x, y, z;
};

std::vector<Robot> Robots(int n) {
  std::mt19937 rng(2026 + n);
  const double scale = std::sqrt(n / 30.0);
  std::uniform_real_distribution<double> ux(0.0, 4.0 * scale), uy(0.0, 3.0 * scale);
  std::vector<Robot> out;
  for (int l = 0; l < 3; ++l) {
    const int k = n / 3 + (l < n % 3 ? 1 : 0);
    std::vector<Robot> layer;
    while (static_cast<int>(layer.size()) < k) {
      const Robot r{l, static_cast<int>(layer.size()) + 1, ux(rng), uy(rng), 1.2 * l};
      bool ok = true;
      for (const Robot& q : layer) ok = ok && std::hypot(q.x - r.x, q.y - r.y) >= 0.6;
      if (ok) layer.push_back(r);
    }
    out.insert(out.end(), layer.begin(), layer.end());
  }
  return out;
}

bool Linked(const Robot& a, const Robot& b, bool disk) {
  return !disk || std::hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= 2.5;
}

std::string Id(const Robot& r) { return "l" + std::to_string(r.layer + 1) + "." + std::to_string(r.number); }

std::string InstanceYaml(int n, bool disk, int budget) {
  const std::vector<Robot> robots = Robots(n);
  std::ostringstream c;
  c.precision(10);
  c << "model:\n  game: mas-connectivity\n  weight: {plugin: exponential-decay}\n  layers:\n";
  for (int l = 0; l < 3; ++l) {
    c << "    - {name: l" << l + 1 << ", altitude: " << 1.2 * l << ", min_distance: 0.5, links: ";
    if (!disk) {
      c << "complete";
    } else {
      c << "[";
      bool first = true;
      for (const Robot& a : robots)
        for (const Robot& b : robots)
          if (a.layer == l && b.layer == l && a.number < b.number && Linked(a, b, true)) {
            c << (first ? "" : ", ") << "[" << a.number << ", " << b.number << "]";
            first = false;
          }
      c << "]";
    }
    c << ", robots: [";
    bool first = true;
    for (const Robot& r : robots)
      if (r.layer == l) {
        c << (first ? "" : ", ") << "[" << r.x << ", " << r.y << "]";
        first = false;
      }
    c << "]}\n";
  }
  c << "  cross_layer: {min_distance: 0.5, links: ";
  if (!disk) {
    c << "complete";
  } else {
    c << "[";
    bool first = true;
    for (const Robot& a : robots)
      for (const Robot& b : robots)
        if (a.layer < b.layer && Linked(a, b, true)) {
          c << (first ? "" : ", ") << "[" << Id(a) << ", " << Id(b) << "]";
          first = false;
        }
    c << "]";
  }
  c << "}\ngame:\n  concept: nash\n  players:\n";
  for (int l = 0; l < 3; ++l)
    c << "    - name: P" << l + 1 << "\n      plugin: mas-operator\n      controls: [l" << l + 1
      << "]\n      formulation: linearized\n      anticipates:\n        concept: stackelberg\n"
      << "        follower: {plugin: jamming-exact, budget: " << budget << "}\n";
  return c.str();
}

Composition ComposeInstance(int n, bool disk, int budget) {
  return Compose(Plugins(), LoadDocumentString(InstanceYaml(n, disk, budget), "<spectral>"));
}

double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The follower, timed: every call's CPU time (of this thread: the attacker
// runs on it, with one BLAS thread) is added up. CPU rather than wall time,
// since the machine measured on is shared.
class TimedAttacker : public Attacker, public ActionEvaluation {
 public:
  explicit TimedAttacker(const FollowerNode& inner)
      : inner_(*inner.follower), actions_(*inner.action_set), evaluation_(*inner.evaluation) {}
  mutable double seconds = 0.0;
  mutable long calls = 0;

 private:
  template <typename F>
  auto Timed(F f) const {
    const double t0 = ThreadSeconds();
    auto out = f();
    seconds += ThreadSeconds() - t0;
    return out;
  }

 public:
  std::vector<std::shared_ptr<const Action>> Actions(const State& s) const override {
    return Timed([&] { return actions_.Actions(s); });
  }
  AttackResponse BestResponse(const State& s) const override {
    ++calls;
    return Timed([&] { return inner_.BestResponse(s); });
  }
  double ValueAfter(const State& s, const Action& a) const override {
    return Timed([&] { return evaluation_.ValueAfter(s, a); });
  }

 private:
  const Follower& inner_;
  const FiniteActionSet& actions_;
  const ActionEvaluation& evaluation_;
};

void BM_RobustResponse(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0)), psi = static_cast<int>(st.range(1));
  const bool disk = st.range(2) == 1;
  Composition c = ComposeInstance(n, disk, psi);
  const std::unique_ptr<State> start = c.game->InitialState();
  double attacker = 0.0;
  long calls = 0, responses = 0;
  Response r;
  for (auto _ : st) {
    st.PauseTiming();
    Composition fresh = ComposeInstance(n, disk, psi);  // no warm start from a previous response
    PlayerNode& node = fresh.players[0];
    auto timed = std::make_shared<TimedAttacker>(*node.follower);
    node.follower = ComposeFollower(timed, "timed");
    st.ResumeTiming();
    r = node.subgame->Respond(node, *start, *fresh.solver);
    attacker += timed->seconds;
    calls += timed->calls;
    ++responses;
  }
  if (!IsUsable(r.solve.status)) st.SkipWithError(r.solve.solver_message.c_str());
  auto game = std::dynamic_pointer_cast<mas::MasGame>(c.game);
  st.counters["links"] = static_cast<double>(game->model().links().size());
  st.counters["alpha"] = r.value;
  st.counters["attacker_s"] = attacker / responses;
  st.counters["attacker_calls"] = static_cast<double>(calls) / responses;
  st.counters["solver_s"] = r.solve.seconds;
  st.counters["rounds"] = r.details.value("scenario_rounds", 1);
}

mas::CutGraph StartGraph(const mas::MasGame& game) {
  mas::CutGraph g;
  g.num_robots = game.model().num_robots();
  g.links = &game.model().links();
  g.weights = mas::LinkWeights(game.model(), game.model().initial_positions());
  for (int k = 0; k < static_cast<int>(g.links->size()); ++k) g.candidates.push_back(k);
  return g;
}

// range(arg) 0: without the resolvent (the search as it was before bound 5
// of docs/model.md §1a), for before/after rows; 1: the default.
mas::BranchAndBoundOptions OptionsOf(const benchmark::State& st, int arg) {
  mas::BranchAndBoundOptions o;
  if (st.range(arg) == 0) o.resolvent_min_robots = std::numeric_limits<int>::max();
  return o;
}

// The exact attack by branch and bound on `g` with budget ψ, timed; its search
// counts as counters and its value and cut (link indices) as the label.
void TimeExactAttack(benchmark::State& st, const mas::CutGraph& g, int psi) {
  const mas::BranchAndBoundOptions options = OptionsOf(st, 3);
  mas::CutResult r;
  for (auto _ : st) {
    r = mas::ExactCut(g, psi, mas::CutSearch::kBranchAndBound, options);
    benchmark::DoNotOptimize(r.value);
  }
  st.counters["links"] = static_cast<double>(g.links->size());
  st.counters["nodes"] = static_cast<double>(r.nodes);
  st.counters["eigen_solves"] = static_cast<double>(r.eigen_solves);
  st.counters["bound_evals"] = static_cast<double>(r.bound_evaluations);
  std::ostringstream label;
  label.precision(13);
  label << "value " << r.value << " cut";
  for (int k : r.links) label << " " << k;
  st.SetLabel(label.str());
}

void BM_ExactAttack(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0)), psi = static_cast<int>(st.range(1));
  Composition c = ComposeInstance(n, st.range(2) == 1, psi);
  auto game = std::dynamic_pointer_cast<mas::MasGame>(c.game);
  TimeExactAttack(st, StartGraph(*game), psi);
}

// The same on the disk instances of scale_instances.h (gig_scale_config N
// LAYERS disk ψ all DENSITY: sparser, about 12–19 neighbours at density 0.3).
void BM_ExactAttackScale(benchmark::State& st) {
  bench::ScaleInstance in;
  in.robots = static_cast<int>(st.range(0));
  in.layers = static_cast<int>(st.range(1));
  in.budget = static_cast<int>(st.range(2));
  in.disk = true;
  in.disk_density = 0.3;
  Composition c = Compose(Plugins(), LoadDocumentString(bench::ScaleConfig(in), "<scale>"));
  auto game = std::dynamic_pointer_cast<mas::MasGame>(c.game);
  TimeExactAttack(st, StartGraph(*game), in.budget);
}

Eigen::MatrixXd CompleteLaplacian(int n) {
  std::mt19937 rng(n);
  std::uniform_real_distribution<double> w(0.05, 2.0);
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double x = w(rng);
      l(i, j) = l(j, i) = -x;
      l(i, i) += x;
      l(j, j) += x;
    }
  return l;
}

void BM_NodeSpectrum(benchmark::State& st) {
  const Eigen::MatrixXd l = CompleteLaplacian(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    mas::ProjectedSpectrum s = mas::SpectrumOnOnesComplement(l);
    benchmark::DoNotOptimize(s.values.data());
  }
}

struct Network {
  int n;
  std::vector<mas::Link> links;
  Eigen::VectorXd weights;
};

Network NetworkOfInstance(int n, bool disk) {
  Composition c = ComposeInstance(n, disk, 1);
  auto game = std::dynamic_pointer_cast<mas::MasGame>(c.game);
  return {game->model().num_robots(), game->model().links(),
          mas::LinkWeights(game->model(), game->model().initial_positions())};
}

void BM_Lambda2Dense(benchmark::State& st) {
  const Network net = NetworkOfInstance(static_cast<int>(st.range(0)), st.range(1) == 1);
  for (auto _ : st) {
    mas::Spectrum s = mas::FiedlerSpectrum(mas::Laplacian(net.n, net.links, net.weights));
    benchmark::DoNotOptimize(s.lambda2);
  }
  st.counters["links"] = static_cast<double>(net.links.size());
}

#ifdef GIG_BENCH_HAS_LANCZOS
void BM_Lambda2Lanczos(benchmark::State& st) {
  const Network net = NetworkOfInstance(static_cast<int>(st.range(0)), st.range(1) == 1);
  for (auto _ : st) {
    mas::Spectrum s = mas::LanczosFiedlerSpectrum(net.n, net.links, net.weights);
    benchmark::DoNotOptimize(s.lambda2);
  }
  st.counters["links"] = static_cast<double>(net.links.size());
}
BENCHMARK(BM_Lambda2Lanczos)
    ->ArgsProduct({{60, 120, 240, 480, 960}, {1}})
    ->Unit(benchmark::kMillisecond);
#endif

BENCHMARK(BM_NodeSpectrum)->Arg(30)->Arg(60)->Arg(90)->Arg(120)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lambda2Dense)->ArgsProduct({{60, 120, 240, 480, 960}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactAttack)
    ->ArgsProduct({{30, 60}, {1, 2, 3}, {0, 1}, {1}})
    ->Unit(benchmark::kMillisecond);
// Swarm scale (issue 26): disk networks, ψ = 2 up to 1,000 robots, ψ = 3 at
// 200; the last argument 1 with the resolvent (the default), 0 without (the
// search before it: minutes at 1,000 robots; run the 0 rows by name).
BENCHMARK(BM_ExactAttack)
    ->Args({200, 2, 1, 1})
    ->Args({400, 2, 1, 1})
    ->Args({600, 2, 1, 1})
    ->Args({1000, 2, 1, 1})
    ->Args({1000, 1, 1, 1})
    ->Args({200, 3, 1, 1})
    ->Args({200, 2, 1, 0})
    ->Args({400, 2, 1, 0})
    ->Args({600, 2, 1, 0})
    ->Args({1000, 2, 1, 0})
    ->Args({200, 3, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// gig_scale_config N 5 disk ψ all 0.3 (N/5 robots per layer).
BENCHMARK(BM_ExactAttackScale)
    ->Args({200, 5, 2, 1})
    ->Args({400, 5, 2, 1})
    ->Args({600, 5, 2, 1})
    ->Args({1000, 5, 2, 1})
    ->Args({1000, 5, 1, 1})
    ->Args({200, 5, 3, 1})
    ->Args({200, 5, 2, 0})
    ->Args({400, 5, 2, 0})
    ->Args({600, 5, 2, 0})
    ->Args({1000, 5, 2, 0})
    ->Args({200, 5, 3, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_RobustResponse)
    ->Args({30, 3, 0})
    ->Args({60, 2, 0})
    ->Args({60, 3, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
