// The one function of libgig-sweep-mpi.so (sweep_mpi_loader.h): gig sweep's
// MPI ranks (sweep/sweep_mpi.cpp) with OpenMPI and Boost.MPI, in a library of
// their own so that no other command loads them.
#include "sweep/sweep_mpi.h"

extern "C" __attribute__((visibility("default"))) int gig_sweep_mpi_run(const gig::sweep::SweepOptions& options,
                                                                       std::ostream& out) {
  return gig::sweep::RunSweepMpi(options, out);
}
