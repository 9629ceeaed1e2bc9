// The manifest of the solver-selection plugin library (libgig-auto.so): one
// solver, "auto", which solves each program with `small`, `large` or `huge`
// by the size of its largest matrix block (size_switch_solver.h).
// Example:  solver: {plugin: auto, threshold: 20, large: {plugin: sdpa, epsilonStar: 1e-8}}
#include <memory>
#include <string>

#include "gig/config.h"
#include "gig/deferred_solver.h"
#include "gig/nested_solver.h"
#include "gig/plugin.h"
#include "gig/registry.h"
#include "gig/slot.h"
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

// Whether tier `key` can be made at its first solve instead of now: its
// section is its conic plugin's defaults exactly, as the indexes record
// them, so that nothing about it can fail that composition would have to
// report (a section with other options, another kind or family, or a plugin
// not indexed so, is made now, with its errors). A run that solves no conic
// program (a finite game) then loads none of the tiers' libraries.
bool CanWait(const gig::CreateContext& ctx, const std::string& key, std::string* name) {
  const YAML::Node section = ctx.params.Raw(key);
  if (!section || !section.IsMap() || !section["plugin"] || !section["plugin"].IsScalar()) return false;
  *name = section["plugin"].Scalar();
  const gig::IndexedPlugin* indexed = ctx.registry->IndexedDefaults(*name, gig::kind::kSolver);
  if (*name == "auto" || indexed == nullptr || indexed->family != "conic") return false;
  YAML::Node alone(YAML::NodeType::Map);
  alone["plugin"] = *name;
  const YAML::Node defaults = gig::IndexedDefaultSection(*ctx.registry, gig::kind::kSolver, alone);
  return defaults && gig::ToJson(defaults) == gig::ToJson(section);
}

// Tier `key`: made now, or (CanWait) at its first solve through the same
// registry, which outlives the run's solves (it holds the plugin libraries).
std::shared_ptr<gig::ConicSolver> Tier(const gig::CreateContext& ctx, const std::string& key,
                                       std::string* name) {
  if (ctx.registry == nullptr || !CanWait(ctx, key, name)) return MakeSolver(ctx, key, name);
  // A copy of the section's view (CreateContext refers to the caller's).
  return std::make_shared<gig::DeferredConicSolver>(
      [params = ctx.params, game = ctx.game, registry = ctx.registry, key] {
        const gig::CreateContext later{params, game, registry};
        std::string made;
        return MakeSolver(later, key, &made);
      });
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
    tiers[0].solver = Tier(ctx, "small", &tiers[0].name);
    tiers[1].solver = Tier(ctx, "large", &tiers[1].name);
    tiers[1].from = threshold;
    tiers[2].solver = Tier(ctx, "huge", &tiers[2].name);
    tiers[2].from = subspace_from;
    return std::make_unique<gig::SizeSwitchSolver>(std::move(tiers));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
