// What a run loads at start. The solvers with CSDP, SDPA, MUMPS and OpenBLAS
// are in engines opened at the first solve (gig/deferred_solver.h), and
// auto's tiers that keep their defaults are checked from the plugin indexes
// and made at their first solve too (gig/slot.h, IndexedDefaultSection): a
// finite game, which solves no conic program, loads none of the tiers'
// plugins or engines; a game that solves with CSDP loads CSDP's plugin and
// engine (the check sees a load when there is one). OpenMPI is opened by `gig
// sweep` under mpirun only (sweep_mpi_loader.h), never by `gig run`. What the
// process loads is read from the dynamic loader's own log (LD_DEBUG=files).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// Runs `gig <args>` and returns the files the dynamic loader opened, one a
// line (from its log's "file=<path> [...]; generating link map" lines).
std::string LoadedFiles(const std::string& name, const std::string& args) {
  const std::string dir = TempDir(name);
  const CommandResult r = RunGig(args + " -o " + dir + "/out -q",
                                 "LD_DEBUG=files LD_DEBUG_OUTPUT=" + dir + "/loader");
  EXPECT_EQ(r.status, 0) << r.output;
  std::string files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("loader", 0) != 0) continue;
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      const auto at = line.find("file=");
      if (at == std::string::npos || line.find("generating link map") == std::string::npos) continue;
      files += line.substr(at + 5, line.find(' ', at) - at - 5) + "\n";
    }
  }
  EXPECT_THAT(files, HasSubstr("libgig.so")) << "the loader logged nothing";
  return files;
}

const char* const kConicLibraries[] = {"libgig-csdp-engine.so", "libgig-sdpa-engine.so",
                                       "libgig-subspace-engine.so", "libsdp.so", "libdmumps",
                                       "libopenblas", "liblapack"};

TEST(SolverEngineLoading, FiniteGameUnderTheDefaultSolverLoadsNoConicLibrary) {
  const std::string files = LoadedFiles("engine-finite", "run " + ExamplePath("finite/equilibria.yaml"));
  // The default solver's plugin is loaded (composition makes it) ...
  EXPECT_THAT(files, HasSubstr("/libgig-auto.so"));
  // ... but not its tiers' plugins, nor any numeric code.
  for (const char* tier : {"/libgig-csdp.so", "/libgig-sdpa.so", "/libgig-subspace.so"})
    EXPECT_THAT(files, Not(HasSubstr(tier)));
  for (const char* library : kConicLibraries) EXPECT_THAT(files, Not(HasSubstr(library)));
}

TEST(MpiLoading, RunLoadsNoMpiLibrary) {
  const std::string files = LoadedFiles("mpi-run", "run " + ExamplePath("finite/equilibria.yaml"));
  for (const char* library : {"libmpi", "libboost_mpi", "libopen-pal", "libgig-sweep-mpi"})
    EXPECT_THAT(files, Not(HasSubstr(library)));
}

TEST(SolverEngineLoading, ConicGameLoadsTheEngineOfTheSolverThatSolves) {
  const std::string files =
      LoadedFiles("engine-case1", "run " + ExamplePath("paper/case1.yaml") + " --set game.schedule.max_steps=1");
  EXPECT_THAT(files, HasSubstr("/libgig-csdp.so"));  // auto's small tier, made at its first solve
  EXPECT_THAT(files, HasSubstr("/libgig-csdp-engine.so"));
  EXPECT_THAT(files, HasSubstr("libsdp.so"));
  EXPECT_THAT(files, Not(HasSubstr("libgig-sdpa-engine.so")));  // no block as large as 14
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::testing
