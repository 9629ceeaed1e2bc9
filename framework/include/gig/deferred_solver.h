// A conic solver whose numeric code lives in a library of its own, the
// solver plugin's engine (CSDP with OpenBLAS and LAPACK, SDPA with MUMPS,
// ...), opened when the solver is first used, not when its plugin is.
//
// Why: a plugin's factory runs at composition (`auto` makes a tier given
// options there too; a tier that keeps its plugin's defaults waits for the
// first solve), so a plugin that linked its numeric libraries would load
// them (and OpenBLAS's threads) into runs that solve no conic program, a
// finite game's. With the engine apart, the plugin's factory
// still reads and checks every option (the same errors at the same key
// paths, at composition); only the making of the solver itself waits for the
// first Solve or WorkingMemory.
//
// Engines are installed in <libdir>/gig/engines, beside the plugin folder
// (<libdir>/gig/plugins), where the registry never looks: an engine is no
// plugin and has no index; it is opened by its plugin only.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gig/program_memory.h"
#include "gig/solver.h"

namespace gig {

class GIG_API DeferredConicSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  using Make = std::function<std::shared_ptr<ConicSolver>()>;
  // `make` is called once, at the first Solve or WorkingMemory (from any
  // thread); if it throws, the next call tries again.
  explicit DeferredConicSolver(Make make);
  ~DeferredConicSolver() override;

  SolveResult Solve(const ConvexProgram& program) override;
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override;

  // Whether the solver has been made (tests: composing made none).
  bool made() const;

 private:
  ConicSolver& Made() const;

  Make make_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<ConicSolver> solver_;
};

// The function `entry` of the engine library `file` (e.g.
// "libgig-csdp-engine.so") in the engines folder beside the folder of the
// library that holds `anchor` (an address in the calling plugin:
// <dir>/../engines/<file>). The library is never closed: an engine's
// numeric libraries (OpenBLAS) keep threads and thread-local state until the
// process exits. Throws PluginError naming the file when it cannot be
// opened or lacks `entry`.
struct EngineEntry {
  std::shared_ptr<void> library;
  void* function = nullptr;
};
GIG_API EngineEntry OpenEngineEntry(const void* anchor, const std::string& file,
                                    const std::string& entry);

// A solver made by an engine's entry, deleted by the engine's code (its
// virtual destructor); it holds `library` as it lives.
GIG_API std::shared_ptr<ConicSolver> HoldingEngine(ConicSolver* made, std::shared_ptr<void> library);

// The engine folder for a plugin at `plugin_path`: <its folder>/../engines.
GIG_API std::string EngineFolderFor(const std::string& plugin_path);

// What `gig plugins --check` says of the engines beside the given plugin
// libraries (each EngineFolderFor theirs that exists): one problem per
// engine file that is cut short or cannot be loaded with every symbol
// resolved (a numeric library missing), naming the file; empty when all
// load. Each engine is closed again.
GIG_API std::vector<std::string> SolverEngineProblems(const std::vector<std::string>& plugin_libraries);

}  // namespace gig
