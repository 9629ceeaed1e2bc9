#include "sweep_mpi_loader.h"

#include <dlfcn.h>

#include <iostream>

#include "commands.h"

namespace gig::app {

int RunSweepOverMpi(const sweep::SweepOptions& options, std::ostream& out) {
  // Found through gig's RUNPATH (its lib folder, as libgig.so is).
  // RTLD_GLOBAL: OpenMPI's components, opened by OpenMPI itself, resolve
  // their symbols in libmpi and libopen-pal through the global scope.
  constexpr const char* kLibrary = "libgig-sweep-mpi.so";
  void* handle = dlopen(kLibrary, RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    std::cerr << "gig sweep: error: cannot load " << kLibrary << " (the MPI ranks): " << (why ? why : "unknown error")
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
