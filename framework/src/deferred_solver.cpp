#include "gig/deferred_solver.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <utility>

#include "elf_image_check.h"
#include "gig/error.h"

namespace gig {

DeferredConicSolver::DeferredConicSolver(Make make) : make_(std::move(make)) {}

DeferredConicSolver::~DeferredConicSolver() = default;

ConicSolver& DeferredConicSolver::Made() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!solver_) {
    std::shared_ptr<ConicSolver> made = make_();
    if (!made) throw PluginError("a solver engine made no solver");
    solver_ = std::move(made);
  }
  return *solver_;
}

bool DeferredConicSolver::made() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return solver_ != nullptr;
}

SolveResult DeferredConicSolver::Solve(const ConvexProgram& program) { return Made().Solve(program); }

MemoryPlan DeferredConicSolver::WorkingMemory(const ProgramShape& shape) const {
  return SolverWorkingMemory(Made(), shape);
}

std::string EngineFolderFor(const std::string& plugin_path) {
  const std::string::size_type slash = plugin_path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : plugin_path.substr(0, slash);
  return folder + "/../engines";
}

EngineEntry OpenEngineEntry(const void* anchor, const std::string& file, const std::string& entry) {
  Dl_info info{};
  if (dladdr(anchor, &info) == 0 || info.dli_fname == nullptr)
    throw PluginError("cannot tell which library asks for the solver engine " + file);
  const std::string path = EngineFolderFor(info.dli_fname) + "/" + file;
  // As for plugins: a file cut short is refused, not mapped into a SIGBUS.
  if (const std::string problem = ElfImageProblem(path); !problem.empty())
    throw PluginError("cannot load the solver engine " + path + ": " + problem);
  // RTLD_LOCAL as for plugins: the engine's symbols (CSDP's, SDPA's) stay
  // out of the global namespace.
  void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw PluginError("cannot load the solver engine " + path + ": " + (why ? why : "unknown error"));
  }
  EngineEntry e;
  // Never closed (the handle is kept for the process): an engine's numeric
  // libraries (OpenBLAS) keep threads and thread-local state that must not
  // be unmapped under them; LeakSanitizer's scan at exit crashed on a
  // closed one.
  e.library = std::shared_ptr<void>(handle, [](void*) {});
  e.function = dlsym(handle, entry.c_str());
  if (e.function == nullptr)
    throw PluginError("the solver engine " + path + " has no function " + entry);
  return e;
}

std::vector<std::string> SolverEngineProblems(const std::vector<std::string>& plugin_libraries) {
  std::set<std::string> folders;
  for (const std::string& library : plugin_libraries) {
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::weakly_canonical(EngineFolderFor(library), ec);
    if (!ec && std::filesystem::is_directory(folder, ec)) folders.insert(folder.string());
  }
  std::vector<std::string> problems;
  for (const std::string& folder : folders) {
    std::vector<std::string> engines;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
      if (entry.path().extension() == ".so") engines.push_back(entry.path().string());
    std::sort(engines.begin(), engines.end());
    for (const std::string& path : engines) {
      if (const std::string problem = ElfImageProblem(path); !problem.empty()) {
        problems.push_back("cannot load the solver engine " + path + ": " + problem);
        continue;
      }
      // RTLD_NOW: every symbol resolved now, so a numeric library that is
      // missing or too old shows here, not at the first solve.
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        const char* why = dlerror();
        problems.push_back("cannot load the solver engine " + path + ": " + (why ? why : "unknown error"));
        continue;
      }
      dlclose(handle);
    }
  }
  return problems;
}

std::shared_ptr<ConicSolver> HoldingEngine(ConicSolver* made, std::shared_ptr<void> library) {
  if (made == nullptr) return nullptr;
  // The deleter's code is the engine's (a virtual destructor); the captured
  // handle goes last.
  return std::shared_ptr<ConicSolver>(made, [library = std::move(library)](ConicSolver* s) { delete s; });
}

}  // namespace gig
