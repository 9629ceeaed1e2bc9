// The manifest of the subspace solver plugin library (libgig-subspace.so): one
// conic solver, "subspace", which solves programs with large LMI blocks by
// restricting them to growing subspaces (subspace_solver.h).
// Example:  solver: {plugin: subspace, inner: {plugin: sdpa}, min_block: 300}
// The solver itself is in the engine (subspace_engine.h), opened at the first solve.
#include <memory>
#include <string>

#include "gig/deferred_solver.h"
#include "gig/nested_solver.h"
#include "gig/plugin.h"
#include "subspace_engine.h"

namespace {

std::shared_ptr<gig::ConicSolver> MakeSubspaceSolver(std::shared_ptr<gig::ConicSolver> inner,
                                                     const std::string& inner_name,
                                                     const gig::SubspaceOptions& options) {
  const gig::EngineEntry engine = gig::OpenEngineEntry(reinterpret_cast<const void*>(&MakeSubspaceSolver),
                                                       gig::kSubspaceEngineFile, gig::kSubspaceEngineEntry);
  return gig::HoldingEngine(
      reinterpret_cast<gig::SubspaceEngineMake>(engine.function)(std::move(inner), inner_name, options),
      engine.library);
}

gig::Schema SubspaceSchema() {
  const gig::SubspaceOptions d;
  gig::Schema s;
  s.Slot("inner", gig::kind::kSolver, "the conic solver of the restricted programs")
      .DefaultNode(YAML::Load("{plugin: sdpa}"));
  s.Int("min_block", "LMI blocks of this side or more are restricted to subspaces")
      .Default(d.min_block).Min(2);
  s.Int("initial_vectors", "the start: this many lowest eigenvectors of each large block at y = 0")
      .Default(d.initial_vectors).Min(1);
  s.Int("added_vectors", "at most this many violated eigenvectors added per block and round")
      .Default(d.added_vectors).Min(1);
  s.Double("tolerance", "done when λ_min(F(y)) ≥ −tolerance · max(1, max |F0|) for every block "
                        "(for an eigenvalue program also ≥ −5e-7 · |t|, docs/model.md §2b)")
      .Default(d.tolerance).Min(0.0, true).Max(1e-2);
  s.Int("max_rounds", "rounds before the whole program is solved instead").Default(d.max_rounds).Min(1);
  s.Double("max_fraction", "a basis past this share of its block's side: the whole program is solved")
      .Default(d.max_fraction).Min(0.0, true).Max(1.0);
  s.Bool("remember", "start from the subspaces the last solve of the same program family ended with")
      .Default(d.remember);
  s.Int("remembered_vectors", "at most this many remembered vectors per block (the lowest Ritz vectors)")
      .Default(d.remembered_vectors).Min(1);
  s.Bool("small_blocks", "solve the restricted programs by the small-block interior-point method "
                         "first (the inner solver when it does not reach its tolerances)")
      .Default(d.small_blocks);
  return s;
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-subspace";

  gig::PluginSpec spec;
  spec.name = "subspace";
  spec.kind = gig::kind::kSolver;
  spec.version = "1.0.0";
  spec.summary = "large LMI blocks restricted to growing eigen-subspaces, solved by an inner solver";
  spec.schema = SubspaceSchema();
  spec.family = "conic";
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    const gig::Params& p = ctx.params;
    gig::SubspaceOptions o;
    o.min_block = p.GetInt("min_block");
    o.initial_vectors = p.GetInt("initial_vectors");
    o.added_vectors = p.GetInt("added_vectors");
    o.tolerance = p.GetDouble("tolerance");
    o.max_rounds = p.GetInt("max_rounds");
    o.max_fraction = p.GetDouble("max_fraction");
    o.remember = p.GetBool("remember");
    o.remembered_vectors = p.GetInt("remembered_vectors");
    o.small_blocks = p.GetBool("small_blocks");
    // sparse_checks_from and value_tolerance are not keys: a new key would
    // enter the recorded configuration of every run that names no solver
    // (auto's defaults).
    std::string inner_name;
    auto inner = gig::CreateNestedConicSolver(ctx, "inner", "subspace",
                                              "the restricted programs are SDPs: name csdp or sdpa",
                                              &inner_name);
    // The inner solver is made (and checked) now, the subspace solver at its first use.
    return std::make_unique<gig::DeferredConicSolver>(
        [inner, inner_name, o] { return MakeSubspaceSolver(inner, inner_name, o); });
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
