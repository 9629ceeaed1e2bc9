// `gig run` never loses or mixes results: a bad -o fails before anything is
// solved; one folder, one run at a time; a pair published at once; SIGINT and
// SIGTERM keep the steps so far; --resume continues to the result an
// uninterrupted run gives.
#include <sys/mount.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "gig/output_folder.h"
#include "gig/result_pair.h"
#include "run_helpers.h"
#include "run_process.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::set<std::string> Names(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The folder holds one whole result and nothing half-written.
void ExpectOnePair(const std::string& dir) {
  EXPECT_EQ(Names(dir), (std::set<std::string>{kLockFileName, "run.json", "steps.csv"})) << dir;
  EXPECT_EQ(ResultPairProblem(dir + "/run.json", Read(dir + "/run.json")), std::nullopt);
}

// A result with its timings (and the table checksum, which covers them) taken out.
Json WithoutTimings(Json run) {
  run.erase("steps_csv");
  run["summary"].erase("wall_seconds");
  run["summary"].erase("solve_seconds");
  for (auto& s : run["steps"])
    for (auto& m : s["moves"]) m.erase("seconds");
  return run;
}

std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) fields.emplace_back();
    else fields.back() += ch;
  }
  return fields;
}

// steps.csv without its <player>.seconds columns.
std::string TableWithoutTimings(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    const auto fields = CsvFields(line);
    if (keep.empty())
      for (const auto& f : fields) keep.push_back(f.size() < 8 || f.substr(f.size() - 8) != ".seconds");
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (i < keep.size() && keep[i]) out += fields[i] + "|";
    out += "\n";
  }
  return out;
}

// One uninterrupted run of each example, to compare resumed runs with.
const std::string& FullRun(const std::string& example) {
  static std::map<std::string, std::string> dirs;
  auto it = dirs.find(example);
  if (it == dirs.end()) {
    const std::string dir = TempDir("full-" + fs::path(example).stem().string()) + "/out";
    const CommandResult r = RunGig("run " + ExamplePath(example) + " -o " + dir + " -q");
    EXPECT_TRUE(r.status == 0 || r.status == 3) << r.output;
    it = dirs.emplace(example, dir).first;
  }
  return it->second;
}

void ExpectSameResult(const std::string& dir, const std::string& example) {
  const std::string full = FullRun(example);
  const Json a = Json::parse(Read(dir + "/run.json"));
  const Json b = Json::parse(Read(full + "/run.json"));
  EXPECT_EQ(a["steps"].size(), b["steps"].size());
  EXPECT_EQ(a["status"], b["status"]);
  EXPECT_TRUE(WithoutTimings(a) == WithoutTimings(b)) << "resumed and uninterrupted runs differ";
  EXPECT_EQ(TableWithoutTimings(Read(dir + "/steps.csv")), TableWithoutTimings(Read(full + "/steps.csv")));
  ExpectOnePair(dir);
}

// ---- 1. -o is checked before anything is solved ----

struct BadOutput {
  std::string name;
  std::string output;    // relative to a fresh folder holding a file "file", or absolute
  std::string expected;  // part of the message
};
void PrintTo(const BadOutput& c, std::ostream* os) { *os << c.name; }

class BadOutputFolder : public ::testing::TestWithParam<BadOutput> {};

TEST_P(BadOutputFolder, IsExit2BeforeAnyStep) {
  const BadOutput& c = GetParam();
  const std::string dir = TempDir("badout-" + c.name);
  std::ofstream(dir + "/file") << "x";
  const std::string out = c.output.empty() || c.output[0] == '/' ? c.output : dir + "/" + c.output;
  const CommandResult r =
      RunGig("run " + ExamplePath("paper/case1.yaml") + " -o '" + out + "' --log-level debug");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(c.expected));
  EXPECT_THAT(r.output, Not(HasSubstr("step 0")));  // nothing solved, not even recorded
  EXPECT_EQ(Names(dir), std::set<std::string>{"file"});
}

INSTANTIATE_TEST_SUITE_P(
    Folders, BadOutputFolder,
    ::testing::Values(BadOutput{"a_file", "file", "not a folder"},
                      BadOutput{"under_a_file", "file/out", "Not a directory"},
                      BadOutput{"dev_null", "/dev/null", "/dev/null: not a folder"},
                      BadOutput{"proc_self", "/proc/self", "/proc/self"},
                      BadOutput{"empty", "", "-o: expected a folder name, got an empty one"}),
    [](const auto& info) { return info.param.name; });

TEST(RunOutput, AReadOnlyFolderIsExit2BeforeAnyStep) {
  const std::string dir = TempDir("readonly") + "/ro";
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a read-only tmpfs here (needs root)";
  const CommandResult r = RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + dir + " --log-level debug");
  ::umount(dir.c_str());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Read-only file system"));
  EXPECT_THAT(r.output, Not(HasSubstr("step 0")));
}

// ---- 5. one run per folder ----

TEST(RunOutput, AFolderInUseIsExit2NamingTheProcessThatHoldsIt) {
  const std::string dir = TempDir("inuse") + "/out";
  const OutputFolder held(dir);  // this process holds it, as a running gig run would
  const CommandResult r = RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + dir + " --log-level debug");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("in use by another gig run (PID " + std::to_string(::getpid()) + ")"));
  EXPECT_THAT(r.output, Not(HasSubstr("step 0")));
  EXPECT_EQ(Names(dir), std::set<std::string>{kLockFileName});
}

// ---- 2. one result, published at once ----

TEST(RunOutput, ANormalRunLeavesOnePairAndNoTemporaryFile) {
  const std::string dir = TempDir("normal") + "/out";
  ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + dir + " -q --set game.schedule.max_steps=3").status, 0);
  ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + dir + " -q --set game.schedule.max_steps=4").status, 0);
  ExpectOnePair(dir);
  EXPECT_EQ(Json::parse(Read(dir + "/run.json"))["steps"].size(), 5u);
}

TEST(RunOutput, ADiskWithRoomForRunJsonOnlyKeepsThePreviousPairAndSaysWhy) {
  // Sizes of the two results, measured on an ordinary folder.
  const std::string probe = TempDir("full-probe");
  const std::string small_args = ExamplePath("paper/case1.yaml") + " -q --set game.schedule.max_steps=1";
  const std::string large_args = ExamplePath("paper/case1.yaml") + " -q --set game.schedule.max_steps=40";
  ASSERT_EQ(RunGig("run " + small_args + " -o " + probe + "/small").status, 0);
  ASSERT_EQ(RunGig("run " + large_args + " -o " + probe + "/large").status, 0);
  auto pages = [](const std::string& file) { return (fs::file_size(file) + 4095) / 4096; };
  const auto size = 4096 * (1 + pages(probe + "/small/run.json") + pages(probe + "/small/steps.csv") +
                            pages(probe + "/large/run.json"));
  const std::string dir = TempDir("full") + "/disk";
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, ("size=" + std::to_string(size)).c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  const CommandResult first = RunGig("run " + small_args + " -o " + dir);
  const CommandResult second = RunGig("run " + large_args + " -o " + dir);
  const std::set<std::string> names = Names(dir);
  const std::string run = Read(dir + "/run.json");
  const auto problem = ResultPairProblem(dir + "/run.json", run);
  ::umount(dir.c_str());
  EXPECT_EQ(first.status, 0) << first.output;
  EXPECT_EQ(second.status, 1) << second.output;
  EXPECT_THAT(second.output, HasSubstr("No space left on device"));
  EXPECT_EQ(names, (std::set<std::string>{kLockFileName, "run.json", "steps.csv"}));
  EXPECT_EQ(problem, std::nullopt);
  EXPECT_EQ(Json::parse(run)["steps"].size(), 2u);  // the first run's result, whole
}

TEST(RunOutput, PlotAndReportRefuseAPairOfTwoRunsNamingBothFiles) {
  const std::string dir = TempDir("mixed");
  for (const char* k : {"2", "3"})
    ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir + "/k" + k +
                     " --set game.schedule.max_steps=" + k)
                  .status,
              0);
  fs::copy_file(dir + "/k3/steps.csv", dir + "/k2/steps.csv", fs::copy_options::overwrite_existing);
  for (const std::string command : {"plot", "report"}) {
    const std::string out = dir + (command == "plot" ? "/figures" : "/report.html");
    const CommandResult r = RunGig(command + " " + dir + "/k2/run.json -o " + out);
    EXPECT_EQ(r.status, 2) << command << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(dir + "/k2/run.json and " + dir + "/k2/steps.csv are not one result"));
    EXPECT_FALSE(fs::exists(out));
  }
}

// ---- 3. signals ----

TEST(RunSignals, SigintStopsAfterTheSolveUnderWayKeepsEveryStepAndResumeFinishesTheRun) {
  const std::string dir = TempDir("sigint") + "/out";
  GigProcess run({"run", ExamplePath("paper/case1.yaml"), "-o", dir, "--log-level", "debug"});
  // The pipe is one page: the run waits for the test once it said more.
  ASSERT_TRUE(run.ReadUntil("step 3:")) << run.output();
  run.Signal(SIGINT);
  const int status = run.Wait();
  ASSERT_TRUE(WIFEXITED(status)) << run.output();
  EXPECT_EQ(WEXITSTATUS(status), 130) << run.output();
  EXPECT_THAT(run.output(), HasSubstr("stopped by SIGINT"));
  ExpectOnePair(dir);
  const Json stopped = Json::parse(Read(dir + "/run.json"));
  EXPECT_EQ(stopped["status"], "interrupted");
  const Json full = WithoutTimings(Json::parse(Read(FullRun("paper/case1.yaml") + "/run.json")));
  ASSERT_GE(stopped["steps"].size(), 4u);
  ASSERT_LT(stopped["steps"].size(), full["steps"].size());
  const Json steps = WithoutTimings(stopped)["steps"];
  for (std::size_t k = 0; k < steps.size(); ++k) EXPECT_EQ(steps[k], full["steps"][k]) << "step " << k;

  const CommandResult resumed = RunGig("run --resume " + dir + " -q");
  EXPECT_EQ(resumed.status, 0) << resumed.output;
  ExpectSameResult(dir, "paper/case1.yaml");
}

TEST(RunSignals, SigtermOnAnNLayerRunExits143AndResumeFinishesTheRun) {
  const std::string example = "n_layer/three_layers.yaml";
  const std::string dir = TempDir("sigterm") + "/out";
  GigProcess run({"run", ExamplePath(example), "-o", dir, "--log-level", "debug"});
  ASSERT_TRUE(run.ReadUntil("step 2:")) << run.output();
  run.Signal(SIGTERM);
  const int status = run.Wait();
  ASSERT_TRUE(WIFEXITED(status)) << run.output();
  EXPECT_EQ(WEXITSTATUS(status), 143) << run.output();
  EXPECT_EQ(Json::parse(Read(dir + "/run.json"))["status"], "interrupted");
  const CommandResult resumed = RunGig("run --resume " + dir + " -q");
  EXPECT_TRUE(resumed.status == 0 || resumed.status == 3) << resumed.output;
  ExpectSameResult(dir, example);
}

TEST(RunSignals, ASecondSignalStopsAtOnceAndLeavesNoTemporaryFile) {
  const std::string dir = TempDir("twice") + "/out";
  GigProcess run({"run", ExamplePath("paper/case1.yaml"), "-o", dir, "--log-level", "debug"});
  ASSERT_TRUE(run.ReadUntil("step 2:")) << run.output();
  run.Signal(SIGINT);
  run.Signal(SIGTERM);
  const int status = run.Wait();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status << run.output();
  // Stopped before writing, or (had the first signal's write begun) one whole pair.
  if (Names(dir) != std::set<std::string>{kLockFileName}) ExpectOnePair(dir);
}

// ---- 4. resume ----

struct StepLimited {
  std::string example;
  int first_limit;
};
void PrintTo(const StepLimited& c, std::ostream* os) { *os << c.example << " " << c.first_limit; }

class ResumeStepLimited : public ::testing::TestWithParam<StepLimited> {};

TEST_P(ResumeStepLimited, WithTheFullLimitEqualsTheUninterruptedRun) {
  const StepLimited& c = GetParam();
  const std::string dir = TempDir("resume-" + fs::path(c.example).stem().string()) + "/out";
  const CommandResult first = RunGig("run " + ExamplePath(c.example) + " -q -o " + dir +
                                     " --set game.schedule.max_steps=" + std::to_string(c.first_limit));
  ASSERT_TRUE(first.status == 0 || first.status == 3) << first.output;
  ASSERT_EQ(Json::parse(Read(dir + "/run.json"))["steps"].size(), static_cast<std::size_t>(c.first_limit + 1));
  const Json full = Json::parse(Read(FullRun(c.example) + "/run.json"));
  const int limit = full["config"]["game"]["schedule"]["max_steps"].get<int>();
  const CommandResult resumed =
      RunGig("run --resume " + dir + " -q --set game.schedule.max_steps=" + std::to_string(limit));
  EXPECT_TRUE(resumed.status == 0 || resumed.status == 3) << resumed.output;
  ExpectSameResult(dir, c.example);
}

INSTANTIATE_TEST_SUITE_P(Examples, ResumeStepLimited,
                         ::testing::Values(StepLimited{"paper/case1.yaml", 5},
                                           StepLimited{"n_layer/three_layers.yaml", 7}));

TEST(Resume, RefusesWhatItCannotContinueExactlyAndWritesNothing) {
  const std::string dir = TempDir("resume-refuse") + "/out";
  ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir + " --set game.schedule.max_steps=4").status, 0);
  const std::string before = Read(dir + "/run.json");
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases{
      {"--resume " + dir, "already took its 4 steps; give a larger limit"},
      {"--resume " + dir + " --set game.players[0].max_move=0.1", "only game.schedule.max_steps may be given"},
      {ExamplePath("paper/case1.yaml") + " --resume " + dir, "give no FILE"},
      {"--resume " + dir + " --set game.schedule.max_steps=3", "recorded 4 steps, more than"},
      {"--resume " + dir + "/nothing", "there is no run"},
  };
  for (const auto& c : cases) {
    const CommandResult r = RunGig("run " + c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.expected)) << c.args;
  }
  // A recorded step that the run does not give again: refused, kept as it was.
  Json run = Json::parse(before);
  run["steps"][2]["lambda2"] = run["steps"][2]["lambda2"].get<double>() + 1e-9;
  const std::string tampered = run.dump(1) + "\n";
  std::ofstream(dir + "/run.json", std::ios::binary) << tampered;
  const CommandResult r = RunGig("run --resume " + dir + " --set game.schedule.max_steps=8");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("taking step 2 again gave another 'lambda2' than the one recorded"));
  EXPECT_EQ(Read(dir + "/run.json"), tampered);
  EXPECT_FALSE(fs::exists(dir + "/nothing"));
}

}  // namespace
}  // namespace gig::testing
