#include <cstdlib>
#include <string>

#include "sweep_mpi.h"

namespace gig::sweep {

namespace {

int EnvInt(std::initializer_list<const char*> names, int fallback) {
  for (const char* name : names)
    if (const char* v = std::getenv(name); v && *v) {
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (end && *end == '\0' && n >= 0 && n < 1 << 24) return static_cast<int>(n);
    }
  return fallback;
}

}  // namespace

int LaunchedRanks() { return EnvInt({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}, 1); }
int LaunchedRank() { return LaunchedRankIfNamed() < 0 ? 0 : LaunchedRankIfNamed(); }
int LaunchedRankIfNamed() { return EnvInt({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}, -1); }

void PreferSharedMemoryOnOneNode() {
  // OpenMPI's default messaging layer (UCX) spends about 0.2 s of every
  // rank's start-up probing network devices; on one node its ob1 layer with
  // shared memory needs none of them. Only when every rank is on this node
  // and the user chose no layer (mpirun --mca pml X sets OMPI_MCA_pml).
  if (std::getenv("OMPI_MCA_pml")) return;
  const int size = EnvInt({"OMPI_COMM_WORLD_SIZE"}, -1);
  if (size > 1 && EnvInt({"OMPI_COMM_WORLD_LOCAL_SIZE"}, -1) == size) ::setenv("OMPI_MCA_pml", "ob1", 0);
}

}  // namespace gig::sweep
