// gig sweep end to end: the tables, resuming (a finished point is never run
// again), a config that changed, failed points and --retry-failed, a signal.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include "../integration/run_process.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

CommandResult Sweep(const std::string& file, const std::string& out, const std::string& more = "") {
  return RunGig("sweep " + file + " -o " + out + " " + more, kTestPlugins);
}

fs::file_time_type Stamp(const std::string& path) { return fs::last_write_time(path); }

std::vector<std::string> PointDirs(const std::string& out) {
  std::vector<std::string> dirs;
  for (const auto& e : fs::directory_iterator(out + "/points")) dirs.push_back(e.path().string());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

TEST(SweepRun, WritesOneRowPerPointAndResumesOnlyWhatIsMissing) {
  const std::string dir = TempDir("resume");
  const std::string file = GeneratorSweep(dir), out = dir + "/out";
  const CommandResult first = Sweep(file, out);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("16 points, 0 done before, 16 to run"), std::string::npos) << first.output;
  const std::string csv = ReadText(out + "/sweep.csv");
  ASSERT_EQ(Lines(csv).size(), 17u);
  EXPECT_EQ(Lines(csv)[0],
            "index,id,game.schedule.tolerance,seed,status,value,follower_value,steps,solves,solver_failures,"
            "wall_seconds,epsilon,error");
  for (const auto& s : Column(csv, "status")) EXPECT_TRUE(s == "converged" || s == "step-limit") << s;
  // Each row's value is its run.json's.
  const auto dirs = PointDirs(out);
  ASSERT_EQ(dirs.size(), 16u);
  const Json run = Json::parse(ReadText(dirs[5] + "/run.json"));
  EXPECT_DOUBLE_EQ(std::stod(Column(csv, "value")[5]), run["summary"][run["value_name"].get<std::string>()].get<double>()) << dirs[5];
  EXPECT_TRUE(fs::exists(out + "/summary.csv"));
  const Json sweep = Json::parse(ReadText(out + "/sweep.json"));
  EXPECT_EQ(sweep["points"].size(), 16u);
  EXPECT_EQ(sweep["points"][5]["config"], run["config"]);  // the resolved config of every point
  EXPECT_EQ(sweep["counts"]["finished"], 16);

  // Run again: nothing runs.
  const auto before = Stamp(dirs[0] + "/run.json");
  const CommandResult again = Sweep(file, out);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("16 done before, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(Stamp(dirs[0] + "/run.json"), before);

  // One run.json gone: only that point runs.
  fs::remove(dirs[7] + "/run.json");
  const CommandResult third = Sweep(file, out);
  ASSERT_EQ(third.status, 0) << third.output;
  EXPECT_NE(third.output.find("15 done before, 1 to run"), std::string::npos) << third.output;
  EXPECT_NE(third.output.find("[1/1] " + fs::path(dirs[7]).filename().string()), std::string::npos) << third.output;
  EXPECT_TRUE(fs::exists(dirs[7] + "/run.json"));
  EXPECT_EQ(Stamp(dirs[0] + "/run.json"), before);
  EXPECT_EQ(WithoutColumns(ReadText(out + "/sweep.csv"), {"wall_seconds"}), WithoutColumns(csv, {"wall_seconds"}));
}

TEST(SweepRun, APointWhoseConfigChangedRunsAgain) {
  const std::string dir = TempDir("hash");
  const std::string file = GeneratorSweep(dir, 2), out = dir + "/out";
  ASSERT_EQ(Sweep(file, out).status, 0);
  const auto dirs = PointDirs(out);
  // Another config recorded in one point's run.json (as if the base config had changed since).
  Json run = Json::parse(ReadText(dirs[1] + "/run.json"));
  run["config"]["game"]["schedule"]["max_steps"] = 61;
  WriteText(dirs[1] + "/run.json", run.dump());
  const CommandResult r = Sweep(file, out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("3 done before, 1 to run"), std::string::npos) << r.output;
  EXPECT_EQ(Json::parse(ReadText(dirs[1] + "/run.json"))["config"]["game"]["schedule"]["max_steps"], 60);
}

// Case 1 with P2 a player that throws on its fail_at_call-th update: 2 fails (at step 8), 100 never.
std::string FailingSweep(const std::string& dir) {
  std::string base = ReadText(ExamplePath("paper/case1.yaml"));
  WriteText(dir + "/base.yaml", base);
  WriteText(dir + "/s.yaml",
            "config: base.yaml\n"
            "set:\n"
            "  game.players[1]: [{name: P2, plugin: test-failing-player, period: 4}]\n"
            "  game.players[1].fail_at_call: [100, 2, 101]\n"
            "  game.schedule.max_steps: [10]\n");
  return dir + "/s.yaml";
}

TEST(SweepRun, AFailedPointIsRecordedTheSweepGoesOnAndRetryFailedRunsIt) {
  const std::string dir = TempDir("failed");
  const std::string file = FailingSweep(dir), out = dir + "/out";
  const CommandResult r = Sweep(file, out);
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("1 of 3 points failed"), std::string::npos) << r.output;
  const std::string csv = ReadText(out + "/sweep.csv");
  EXPECT_EQ(Column(csv, "status"), (std::vector<std::string>{"step-limit", "aborted", "step-limit"}));
  EXPECT_NE(Column(csv, "error")[1].find("test player failed on purpose"), std::string::npos) << csv;
  // The failed point's run.json is kept (status aborted), as gig run keeps it.
  EXPECT_EQ(Json::parse(ReadText(PointDirs(out)[1] + "/run.json"))["status"], "aborted");

  // Again: the failed point is not run, and the status still says it failed.
  const CommandResult again = Sweep(file, out);
  EXPECT_EQ(again.status, 4) << again.output;
  EXPECT_NE(again.output.find("3 done before, 0 to run"), std::string::npos) << again.output;
  EXPECT_NE(Column(ReadText(out + "/sweep.csv"), "error")[1].find("failed on purpose"), std::string::npos);
  // --retry-failed runs it (and only it).
  const CommandResult retry = Sweep(file, out, "--retry-failed");
  EXPECT_EQ(retry.status, 4) << retry.output;
  EXPECT_NE(retry.output.find("2 done before, 1 to run"), std::string::npos) << retry.output;
}

TEST(SweepRun, SigtermStopsAfterThePointUnderWayAndTheNextSweepRunsTheRest) {
  const std::string dir = TempDir("signal");
  WriteText(dir + "/s.yaml", "config: " + ExamplePath("paper/case1.yaml") +
                                 "\nset:\n  game.players[0].max_move: [0.1, 0.12, 0.14, 0.16, 0.18, 0.2]\nrepeat: 3\n");
  const std::string out = dir + "/out";
  GigProcess p({"sweep", dir + "/s.yaml", "-o", out});
  ASSERT_TRUE(p.ReadUntil("[2/18]", 120)) << p.output();
  p.Signal(SIGTERM);
  const int status = p.Wait();
  ASSERT_TRUE(WIFEXITED(status)) << p.output();
  EXPECT_EQ(WEXITSTATUS(status), 143) << p.output();
  const auto statuses = Column(ReadText(out + "/sweep.csv"), "status");
  const auto finished = std::count(statuses.begin(), statuses.end(), "step-limit");
  ASSERT_GE(finished, 2) << p.output();
  ASSERT_LT(finished, 18) << p.output();
  const CommandResult rest = RunGig("sweep " + dir + "/s.yaml -o " + out + " -q");
  EXPECT_EQ(rest.status, 0) << rest.output;
  const CommandResult check = RunGig("sweep " + dir + "/s.yaml -o " + out);
  EXPECT_NE(check.output.find("18 done before, 0 to run"), std::string::npos) << check.output;
  // Without -q a finished point says nothing more; the first resume ran exactly the rest.
  EXPECT_EQ(Column(ReadText(out + "/sweep.csv"), "status"), std::vector<std::string>(18, "step-limit"));
}

TEST(SweepRun, ASecondSweepIntoTheSameFolderIsRefused) {
  const std::string dir = TempDir("locked");
  WriteText(dir + "/s.yaml", "config: " + ExamplePath("paper/case1.yaml") + "\nrepeat: 30\n");
  GigProcess p({"sweep", dir + "/s.yaml", "-o", dir + "/out"});
  ASSERT_TRUE(p.ReadUntil("to run", 120)) << p.output();
  const CommandResult second = RunGig("sweep " + dir + "/s.yaml -o " + dir + "/out");
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("is in use by another gig run"), std::string::npos) << second.output;
  p.Signal(SIGINT);
  p.Wait();
}

}  // namespace
}  // namespace gig::testing
