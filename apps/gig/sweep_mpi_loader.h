// `mpirun -np K gig sweep`: the ranks' code (sweep/sweep_mpi.cpp) is in
// libgig-sweep-mpi.so beside libgig.so, opened here only when mpirun started
// the process. Linked into gig, OpenMPI, hwloc, libevent and Boost.MPI were
// loaded by every command (2.3 ms of CPU per start, docs/performance.md).
#pragma once

#include <iosfwd>

#include "sweep/sweep_session.h"

namespace gig::app {

// Runs the sweep as one of the ranks (RunSweepMpi); this rank's exit status.
// If the library cannot be opened: says why on stderr and returns kExitError.
int RunSweepOverMpi(const sweep::SweepOptions& options, std::ostream& out);

}  // namespace gig::app
