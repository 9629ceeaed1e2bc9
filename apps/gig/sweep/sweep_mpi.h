// `mpirun -np K gig sweep ...`: the points spread over K ranks (Boost.MPI).
// Rank 0 hands out points one at a time as ranks ask for work (points differ
// in cost by 100× and more), records the rows as they arrive and writes the
// tables; it also runs points itself, on a second thread, between messages.
// Every rank writes its own point folders. Built only when CMake finds
// Boost.MPI and MPI (GIG_HAVE_MPI); MPI is initialised only here.
#pragma once

#include <iosfwd>

#include "sweep_session.h"

namespace gig::sweep {

// The ranks this process was started among by mpirun (OpenMPI, MPICH,
// PMIx environment variables), 1 when it was not; and its rank.
int LaunchedRanks();
int LaunchedRank();
// The rank the launcher's environment names, -1 when it names none.
int LaunchedRankIfNamed();

// Chooses OpenMPI's shared-memory messaging (pml ob1) when every rank runs
// on this node and the user chose none: it starts faster than UCX.
void PreferSharedMemoryOnOneNode();

// Runs the sweep as one of the ranks; returns this rank's exit status (rank
// 0's is the sweep's). Only in a build with MPI.
int RunSweepMpi(const SweepOptions& options, std::ostream& out);

}  // namespace gig::sweep
