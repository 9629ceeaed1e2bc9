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
int LaunchedRank() { return EnvInt({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}, 0); }

}  // namespace gig::sweep
