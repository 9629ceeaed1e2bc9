// `mpirun -np 3 --oversubscribe gig sweep` gives the serial sweep's tables,
// timings aside. Skipped when mpirun is missing or gig was built without MPI.
// As root, OpenMPI needs OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM), set here.
#include <gtest/gtest.h>

#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

bool HaveMpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }

// Under AddressSanitizer the ranks run without leak detection: OpenMPI 4.1
// leaves its own allocations at MPI_Finalize (in components it has already
// unloaded, so no suppression can name them). gig's sweep code outside the
// MPI coordinator is leak-checked by the serial sweep tests.
CommandResult Mpirun(int ranks, const std::string& args) {
  const std::string cmd = "env " + kTestPlugins +
                          " ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\""
                          " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np " +
                          std::to_string(ranks) + " --oversubscribe " + GigProgram() + " " + args + " 2>&1";
  CommandResult r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe.get())) r.output += buf.data();
  const int raw = pclose(pipe.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

#ifdef GIG_TEST_HAVE_MPI
#define GIG_SKIP_WITHOUT_MPI() \
  if (!HaveMpirun()) GTEST_SKIP() << "no mpirun on PATH"
#else
#define GIG_SKIP_WITHOUT_MPI() GTEST_SKIP() << "gig was built without MPI (Boost.MPI)"
#endif

TEST(SweepMpi, ThreeRanksGiveTheSerialSweepsTables) {
  GIG_SKIP_WITHOUT_MPI();
  const std::string dir = TempDir("mpi");
  const std::string file = GeneratorSweep(dir, 12);
  const CommandResult serial = RunGig("sweep " + file + " -o " + dir + "/serial", kTestPlugins);
  ASSERT_EQ(serial.status, 0) << serial.output;
  const CommandResult ranks = Mpirun(3, "sweep " + file + " -o " + dir + "/mpi");
  ASSERT_EQ(ranks.status, 0) << ranks.output;
  EXPECT_NE(ranks.output.find("3 ranks"), std::string::npos) << ranks.output;
  const std::string a = ReadText(dir + "/serial/sweep.csv"), b = ReadText(dir + "/mpi/sweep.csv");
  ASSERT_EQ(Lines(b).size(), 25u) << b;
  EXPECT_EQ(WithoutColumns(a, {"wall_seconds"}), WithoutColumns(b, {"wall_seconds"}));
  // The metrics aggregated are value and steps: no timing, so the same statistics.
  EXPECT_EQ(ReadText(dir + "/serial/summary.csv"), ReadText(dir + "/mpi/summary.csv"));
  // Every rank wrote point folders of its own: all of them are there, each with its run.json.
  for (const auto& id : Column(b, "id")) EXPECT_TRUE(std::filesystem::exists(dir + "/mpi/points/" + id + "/run.json")) << id;

  // Resumed under mpirun: nothing left to run.
  const CommandResult again = Mpirun(3, "sweep " + file + " -o " + dir + "/mpi");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("24 done before, 0 to run"), std::string::npos) << again.output;
}

TEST(SweepMpi, ABadAxisStopsEveryRankWithStatus2) {
  GIG_SKIP_WITHOUT_MPI();
  const std::string dir = TempDir("mpi-bad");
  WriteText(dir + "/s.yaml", "config: " + ExamplePath("paper/case1.yaml") + "\nset:\n  game.schedule.max_steps: [0]\n");
  const CommandResult r = Mpirun(2, "sweep " + dir + "/s.yaml -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:3: set.game.schedule.max_steps[0]"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

// The ranks share the check of the points: a bad point that a worker checks
// stops the sweep as the serial check does, with the same message.
TEST(SweepMpi, ABadPointCheckedByAWorkerGivesTheSerialError) {
  GIG_SKIP_WITHOUT_MPI();
  const std::string dir = TempDir("mpi-bad-worker");
  WriteText(dir + "/s.yaml", "config: " + ExamplePath("paper/case1.yaml") + "\nset:\n  game.schedule.max_steps: [5, 0, 6]\n");
  const CommandResult serial = RunGig("sweep " + dir + "/s.yaml -o " + dir + "/serial", kTestPlugins);
  ASSERT_EQ(serial.status, 2) << serial.output;
  const auto error = serial.output.find("gig sweep: error: ");
  ASSERT_NE(error, std::string::npos) << serial.output;
  const std::string message = serial.output.substr(error, serial.output.find('\n', error) - error);
  EXPECT_NE(message.find("max_steps[1]"), std::string::npos) << message;
  const CommandResult r = Mpirun(2, "sweep " + dir + "/s.yaml -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace
}  // namespace gig::testing
