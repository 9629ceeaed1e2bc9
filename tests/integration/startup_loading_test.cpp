// What a run loads at start. The solvers with CSDP, SDPA, MUMPS and OpenBLAS
// are in engines opened at the first solve (gig/deferred_solver.h), and a
// solver section that keeps its plugin's defaults (the default `auto`, and
// auto's tiers) is checked from the plugin indexes and made at its first
// solve too (gig/slot.h, IndexedDefaultSection): a finite game, which solves
// no conic program, loads no solver plugin or engine at all; a game that
// solves with CSDP loads auto, CSDP's plugin and its engine (the check sees a
// load when there is one). OpenMPI is opened by `gig
// sweep` under mpirun only (sweep_mpi_loader.h), never by `gig run`. What the
// process loads is read from the dynamic loader's own log (LD_DEBUG=files).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "example_runs.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// Runs `gig <args>` and returns the files the dynamic loader opened, one a
// line (from its log's "file=<path> [...]; generating link map" lines), and
// the run's run.json in `run` if given.
std::string LoadedFiles(const std::string& name, const std::string& args, Json* run = nullptr) {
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
  if (run != nullptr) *run = ReadRun(dir + "/out");
  return files;
}

const char* const kConicLibraries[] = {"libgig-csdp-engine.so", "libgig-sdpa-engine.so",
                                       "libgig-subspace-engine.so", "libsdp.so", "libdmumps",
                                       "libopenblas", "liblapack"};

TEST(SolverEngineLoading, FiniteGameUnderTheDefaultSolverLoadsNoConicLibrary) {
  const std::string files = LoadedFiles("engine-finite", "run " + ExamplePath("finite/equilibria.yaml"));
  // Neither the default solver's plugin (made at its first solve) nor its
  // tiers' plugins, nor any numeric code.
  for (const char* tier : {"/libgig-auto.so", "/libgig-csdp.so", "/libgig-sdpa.so", "/libgig-subspace.so"})
    EXPECT_THAT(files, Not(HasSubstr(tier)));
  for (const char* library : kConicLibraries) EXPECT_THAT(files, Not(HasSubstr(library)));
}

// The default solver made at its first solve (never, here) is recorded as
// the same solver made at composition: `auto` given an option (its default
// value) is made then, its library loaded.
TEST(SolverEngineLoading, DefaultSolverNotLoadedIsRecordedAsOneThatIs) {
  Json later, now;
  const std::string example = "run " + ExamplePath("finite/equilibria.yaml");
  EXPECT_THAT(LoadedFiles("auto-later", example, &later), Not(HasSubstr("/libgig-auto.so")));
  EXPECT_THAT(LoadedFiles("auto-now", example + " --set solver.plugin=auto --set solver.threshold=14", &now),
              HasSubstr("/libgig-auto.so"));
  EXPECT_EQ(later["plugins"], now["plugins"]);
  EXPECT_EQ(later["config"]["solver"], now["config"]["solver"]);
  bool recorded = false;
  for (const Json& p : later["plugins"])
    recorded = recorded || (p["name"] == "auto" && p["library"].get<std::string>().find("/libgig-auto.so") !=
                                                       std::string::npos);
  EXPECT_TRUE(recorded) << later["plugins"].dump();
}

TEST(MpiLoading, RunLoadsNoMpiLibrary) {
  const std::string files = LoadedFiles("mpi-run", "run " + ExamplePath("finite/equilibria.yaml"));
  for (const char* library : {"libmpi", "libboost_mpi", "libopen-pal", "libgig-sweep-mpi"})
    EXPECT_THAT(files, Not(HasSubstr(library)));
}

TEST(SolverEngineLoading, ConicGameLoadsTheEngineOfTheSolverThatSolves) {
  const std::string files =
      LoadedFiles("engine-case1", "run " + ExamplePath("paper/case1.yaml") + " --set game.schedule.max_steps=1");
  EXPECT_THAT(files, HasSubstr("/libgig-csdp.so"));  // the example's solver
  EXPECT_THAT(files, HasSubstr("/libgig-csdp-engine.so"));
  EXPECT_THAT(files, HasSubstr("libsdp.so"));
  EXPECT_THAT(files, Not(HasSubstr("libgig-sdpa-engine.so")));  // no block as large as 14
}

// `auto` with its defaults alone, made at the first solve: it loads and
// solves as when it was made at composition, CSDP for the example's blocks
// (below 14), the same steps as CSDP named directly.
TEST(SolverEngineLoading, ConicGameMakesTheDefaultAutoAtItsFirstSolve) {
  const std::string run = "run " + ExamplePath("paper/case1.yaml") + " --set game.schedule.max_steps=1";
  Json with_auto, with_csdp;
  const std::string files = LoadedFiles("auto-case1", run + " --set solver.plugin=auto", &with_auto);
  LoadedFiles("csdp-case1", run, &with_csdp);
  EXPECT_THAT(files, HasSubstr("/libgig-auto.so"));
  EXPECT_THAT(files, HasSubstr("/libgig-csdp.so"));  // auto's small tier, made at its first solve
  EXPECT_THAT(files, HasSubstr("/libgig-csdp-engine.so"));
  EXPECT_THAT(files, Not(HasSubstr("libgig-sdpa-engine.so")));
  EXPECT_EQ(WithoutTimings(with_auto["steps"]), WithoutTimings(with_csdp["steps"]));
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::testing
