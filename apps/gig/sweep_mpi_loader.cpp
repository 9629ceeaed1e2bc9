#include "sweep_mpi_loader.h"

#include <dlfcn.h>

#include <iostream>
#include <string>

#include "commands.h"
#include "gig/deferred_solver.h"  // EngineFolderFor: an address in libgig.so

namespace gig::app {

int RunSweepOverMpi(const sweep::SweepOptions& options, std::ostream& out) {
  // Beside libgig.so (both go to the lib folder, in the build and the
  // install tree), by its full path: a bare name would be searched with the
  // RUNPATH of whoever calls dlopen, which under AddressSanitizer is its
  // runtime's interceptor, not gig. RTLD_GLOBAL: OpenMPI's components,
  // opened by OpenMPI itself, resolve their symbols in libmpi and
  // libopen-pal through the global scope.
  constexpr const char* kLibrary = "libgig-sweep-mpi.so";
  Dl_info info{};
  std::string path = kLibrary;
  if (dladdr(reinterpret_cast<const void*>(&EngineFolderFor), &info) != 0 && info.dli_fname != nullptr) {
    const std::string libgig = info.dli_fname;
    const auto slash = libgig.rfind('/');
    if (slash != std::string::npos) path = libgig.substr(0, slash + 1) + kLibrary;
  }
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    std::cerr << "gig sweep: error: cannot load " << path << " (the MPI ranks): " << (why ? why : "unknown error")
              << "\n";
    return kExitError;
  }
  using Run = int (*)(const sweep::SweepOptions&, std::ostream&);
  const auto run = reinterpret_cast<Run>(dlsym(handle, "gig_sweep_mpi_run"));
  if (run == nullptr) {
    std::cerr << "gig sweep: error: " << kLibrary << " has no function gig_sweep_mpi_run\n";
    return kExitError;
  }
  // Never closed: MPI is finalised when the environment made inside ends,
  // and OpenMPI keeps handlers and threads until the process exits.
  return run(options, out);
}

}  // namespace gig::app
