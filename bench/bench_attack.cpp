// Benchmarks of the jamming attackers on the scaled instance: 3 layers of 10
// robots at altitudes 0, 1.2, 2.4, robot k (0..9) of layer γ at
// (k mod 5 + 0.3γ, ⌊k/5⌋ + 0.2γ), the paper's weight (δ = 0.1, c₁ = 2, c₂ = 6),
// every pair linked (435 links), none protected, every link attackable.
//  BM_ScaledExactAttack/ψ/search  the exact attack (search 0: branch and bound,
//                                 1: enumeration), counters: eigen-solves,
//                                 subsets, λ₂ after the cut
//  BM_ScaledGreedyAttack/ψ/iter   the greedy attack (iter 1: iterative), with
//                                 its value and its gap to the exact one
#include <benchmark/benchmark.h>

#include <sstream>

#include "gig/config.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "jamming_exact.h"
#include "jamming_greedy.h"
#include "bench_registry.h"

namespace {

using namespace gig;

using bench::Plugins;

std::string ScaledModelYaml() {
  std::ostringstream y;
  y << "model:\n  game: mas-connectivity\n"
    << "  weight: {plugin: exponential-decay, delta: 0.1, c1: 2, c2: 6}\n"
    << "  cross_layer: {links: complete, min_distance: 0}\n  layers:\n";
  for (int g = 0; g < 3; ++g) {
    y << "    - name: l" << g + 1 << "\n      altitude: " << 1.2 * g << "\n      links: complete\n"
      << "      robots: [";
    for (int k = 0; k < 10; ++k)
      y << (k ? ", " : "") << "[" << (k % 5) + 0.3 * g << ", " << (k / 5) + 0.2 * g << "]";
    y << "]\n";
  }
  return y.str();
}

std::shared_ptr<mas::MasGame> ScaledGame() {
  static std::shared_ptr<mas::MasGame> game = [] {
    Document doc = LoadDocumentString(ScaledModelYaml(), "<scaled>");
    SlotSection model =
        ValidateSlot(Plugins(), kind::kGame, doc.root["model"], "model", doc.source, "game");
    return std::dynamic_pointer_cast<mas::MasGame>(
        CreateFromSlot<Game>(Plugins(), kind::kGame, model, nullptr));
  }();
  return game;
}

void BM_ScaledExactAttack(benchmark::State& st) {
  auto game = ScaledGame();
  const int psi = static_cast<int>(st.range(0));
  const auto search =
      st.range(1) == 0 ? mas::CutSearch::kBranchAndBound : mas::CutSearch::kEnumerate;
  const mas::ExactJammer jammer(game->shared_model(), psi, mas::TargetSet::kAll, search);
  const Eigen::VectorXd w = mas::LinkWeights(game->model(), game->model().initial_positions());
  mas::CutResult r;
  for (auto _ : st) {
    r = jammer.Solve(w);
    benchmark::DoNotOptimize(r.value);
  }
  st.counters["links"] = static_cast<double>(game->model().links().size());
  st.counters["eigen_solves"] = static_cast<double>(r.eigen_solves);
  st.counters["subsets"] = static_cast<double>(r.subsets);
  st.counters["bound_evals"] = static_cast<double>(r.bound_evaluations);
  st.counters["lambda2_after"] = r.value;
  st.counters["lambda2"] = mas::AlgebraicConnectivity(
      mas::Laplacian(game->model().num_robots(), game->model().links(), w));
  std::ostringstream cut;
  cut.precision(12);
  cut << "value " << r.value << " cut ";
  for (int k : r.links) {
    const auto& l = game->model().links()[k];
    cut << game->model().robot_ids()[l.i] << "-" << game->model().robot_ids()[l.j] << " ";
  }
  st.SetLabel(cut.str());
}

void BM_ScaledGreedyAttack(benchmark::State& st) {
  auto game = ScaledGame();
  const int psi = static_cast<int>(st.range(0));
  const mas::GreedyJammer greedy(game->shared_model(), psi, mas::TargetSet::kAll, st.range(1) == 1,
                                 false);
  const mas::GreedyJammer with_gap(game->shared_model(), psi, mas::TargetSet::kAll,
                                   st.range(1) == 1, true);
  const Eigen::VectorXd w = mas::LinkWeights(game->model(), game->model().initial_positions());
  AttackResponse r;
  for (auto _ : st) {
    r = greedy.BestResponseGiven(w);
    benchmark::DoNotOptimize(r.value);
  }
  const AttackResponse g = with_gap.BestResponseGiven(w);
  st.counters["eigen_solves"] = static_cast<double>(r.evaluations);
  st.counters["lambda2_after"] = r.value;
  st.counters["gap"] = g.details["gap"].get<double>();
  std::ostringstream label;
  label.precision(12);
  label << "value " << r.value << " exact " << g.details["exact_value"].get<double>();
  st.SetLabel(label.str());
}

BENCHMARK(BM_ScaledExactAttack)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({3, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaledGreedyAttack)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({3, 0})
    ->Args({2, 1})
    ->Args({3, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
