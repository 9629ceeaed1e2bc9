// The manifest of the solver-selection plugin library (libgig-auto.so): one
// solver, "auto", which solves each program with `small`, `large` or `huge`
// by the size of its largest matrix block (size_switch_solver.h).
// Example:  solver: {plugin: auto, threshold: 20, large: {plugin: sdpa, epsilonStar: 1e-8}}
#include <memory>
#include <string>

#include "gig/nested_solver.h"
#include "gig/plugin.h"
#include "size_switch_solver.h"

namespace {

// The crossovers measured by bench/bench_solvers and bench/bench_scale
// (docs/performance.md): CSDP against SDPA, SDPA against the subspace solver.
constexpr int kDefaultThreshold = 14;
constexpr int kDefaultSubspaceFrom = 400;

gig::Schema AutoSchema() {
  gig::Schema s;
  s.Int("threshold", "largest matrix block side from which `large` solves the program")
      .Default(kDefaultThreshold).Min(1);
  s.Slot("small", gig::kind::kSolver, "the solver for programs whose largest block is below threshold")
      .DefaultNode(YAML::Load("{plugin: csdp}"));
  s.Slot("large", gig::kind::kSolver, "the solver for programs whose largest block is at least threshold")
      .DefaultNode(YAML::Load("{plugin: sdpa}"));
  s.Int("subspace_from", "largest matrix block side from which `huge` solves the program")
      .Default(kDefaultSubspaceFrom).Min(2);
  s.Slot("huge", gig::kind::kSolver, "the solver for programs whose largest block is at least subspace_from")
      .DefaultNode(YAML::Load("{plugin: subspace}"));
  return s;
}

std::shared_ptr<gig::ConicSolver> MakeSolver(const gig::CreateContext& ctx, const std::string& key,
                                             std::string* name) {
  return gig::CreateNestedConicSolver(ctx, key, "auto",
                                      "auto switches between conic solvers, e.g. csdp and sdpa", name);
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-auto";

  gig::PluginSpec spec;
  spec.name = "auto";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "picks a solver per program by block size (CSDP below 14, SDPA from it, subspace from 400)";
  spec.schema = AutoSchema();
  spec.family = "conic";
  // The conic family's default: CSDP for the small programs (the paper's
  // cases), SDPA and the subspace solver where they are faster.
  spec.family_default = true;
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const int threshold = ctx.params.GetInt("threshold");
    const int subspace_from = ctx.params.GetInt("subspace_from");
    if (subspace_from <= threshold)
      throw ctx.params.Error("subspace_from", "must be above threshold (" + std::to_string(threshold) + ")");
    std::vector<gig::SizeSwitchSolver::Tier> tiers(3);
    tiers[0].solver = MakeSolver(ctx, "small", &tiers[0].name);
    tiers[1].solver = MakeSolver(ctx, "large", &tiers[1].name);
    tiers[1].from = threshold;
    tiers[2].solver = MakeSolver(ctx, "huge", &tiers[2].name);
    tiers[2].from = subspace_from;
    return std::make_unique<gig::SizeSwitchSolver>(std::move(tiers));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
