// What a command reads and replaces, and how it stops: -o is a regular file
// (or folder) or a new name, never a device, a FIFO or a link to one, and is
// checked before any work; an input that is not a regular file is refused
// at once instead of blocking; a SIGTERM inside a long exact search stops
// the run within a second; the signal handlers are installed before any
// work; a killed gig plot leaves no staging folder behind.
//
// No test here touches a real device: the devices are reached through
// symbolic links in a temporary folder, and a test checks the link is still
// a link afterwards (a rename onto it would replace the link, not the device).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "run_helpers.h"
#include "run_process.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `gig <args>`, killed after `seconds` (a command that blocks fails the test
// instead of hanging it): the exit status, 137 when it had to be killed.
CommandResult RunGigAtMost(const std::string& args, int seconds) {
  return RunGig(args, "GIG_UNUSED=1 timeout -s KILL " + std::to_string(seconds));
}

std::string Fifo(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  EXPECT_EQ(::mkfifo(path.c_str(), 0644), 0);
  return path;
}

bool IsFifo(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

// A short run of case 1, for the commands that read one.
const std::string& OneStepRun() {
  static const std::string path = [] {
    const std::string dir = TempDir("outputs-run");
    const CommandResult r = RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir +
                                   " --set game.schedule.max_steps=1");
    EXPECT_EQ(r.status, 0) << r.output;
    return dir + "/run.json";
  }();
  return path;
}

// ---- -o FILE: a regular file or a new name ----

struct FileCommand {
  std::string name;
  std::string args;  // before -o
};
void PrintTo(const FileCommand& c, std::ostream* os) { *os << c.name; }

class OutputFile : public ::testing::TestWithParam<FileCommand> {
 protected:
  std::string Args() const {
    std::string a = GetParam().args;
    const auto at = a.find("RUN");
    if (at != std::string::npos) a.replace(at, 3, OneStepRun());
    return a;
  }
};

TEST_P(OutputFile, AFifoIsRefusedWithExit2AndLeftAsItWas) {
  const std::string dir = TempDir("out-fifo-" + GetParam().name);
  const std::string fifo = Fifo(dir, "out");
  const CommandResult r = RunGigAtMost(Args() + " -o " + fifo, 60);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(fifo + ": it is a FIFO; expected a regular file"));
  EXPECT_TRUE(IsFifo(fifo));
}

TEST_P(OutputFile, ALinkToACharacterDeviceIsRefusedAndStaysALink) {
  const std::string dir = TempDir("out-dev-" + GetParam().name);
  const std::string link = dir + "/null";
  fs::create_symlink("/dev/null", link);
  const CommandResult r = RunGigAtMost(Args() + " -o " + link, 60);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(link + ": it is a character device"));
  EXPECT_TRUE(fs::is_symlink(link));
}

TEST_P(OutputFile, AFolderIsRefusedWithExit2) {
  const std::string dir = TempDir("out-dir-" + GetParam().name);
  const CommandResult r = RunGigAtMost(Args() + " -o " + dir, 60);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir + ": it is a folder"));
  EXPECT_TRUE(fs::is_empty(dir));
}

INSTANTIATE_TEST_SUITE_P(Commands, OutputFile,
                         ::testing::Values(FileCommand{"verify", "verify RUN"},
                                           FileCommand{"generate", "generate mas"},
                                           FileCommand{"report", "report RUN"}),
                         [](const auto& info) { return info.param.name; });

// ---- -o DIR: a folder or a new name, checked before any run ----

class OutputFolderOption : public ::testing::TestWithParam<FileCommand> {};

TEST_P(OutputFolderOption, AFileOrAFifoOrALinkToADeviceIsExit2BeforeAnyWork) {
  const std::string dir = TempDir("out-folder-" + GetParam().name);
  std::ofstream(dir + "/file") << "x";
  const std::string fifo = Fifo(dir, "fifo");
  fs::create_symlink("/dev/null", dir + "/null");
  const std::string args = GetParam().args == "plot" ? "plot " + OneStepRun() : GetParam().args;
  for (const std::string target : {"file", "fifo", "null"}) {
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = RunGigAtMost(args + " -o " + dir + "/" + target, 60);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << target << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(dir + "/" + target + ": not a folder")) << target;
    EXPECT_THAT(r.output, Not(HasSubstr("filesystem error"))) << target;
    EXPECT_LT(seconds, 5) << target << ": refused after work";
  }
  EXPECT_EQ(Read(dir + "/file"), "x");
  EXPECT_TRUE(IsFifo(fifo));
  EXPECT_TRUE(fs::is_symlink(dir + "/null"));
}

INSTANTIATE_TEST_SUITE_P(Commands, OutputFolderOption,
                         ::testing::Values(FileCommand{"designs", "designs"}, FileCommand{"explore", "explore"},
                                           FileCommand{"plot", "plot"}),
                         [](const auto& info) { return info.param.name; });

TEST(ExploreOptions, ANegativeOrNonNumericSeedIsExit2) {
  for (const std::string seed : {"-1", "abc", "1.5", "18446744073709551615", ""}) {
    const CommandResult r = RunGigAtMost("explore --starts 1 --seed '" + seed + "' -o " + TempDir("seed"), 60);
    EXPECT_EQ(r.status, 2) << seed << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("--seed: expected a whole number from 0 to 2^63 - 1")) << seed;
  }
}

// ---- inputs: a FIFO is refused, not opened for ever ----

TEST(InputFile, AFifoIsRefusedAtOnceByEveryCommandThatReadsAFile) {
  const std::string dir = TempDir("in-fifo");
  const std::string fifo = Fifo(dir, "in.yaml");
  for (const std::string command : {"run", "config", "sweep", "plot", "report", "verify", "designs", "explore"}) {
    const auto start = std::chrono::steady_clock::now();
    const std::string output = command == "config" ? "" : " -o " + dir + "/out-" + command;
    const CommandResult r = RunGigAtMost(command + " " + fifo + output, 20);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << command << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("it is a FIFO, not a regular file")) << command;
    EXPECT_LT(seconds, 10) << command;
  }
  const CommandResult r = RunGigAtMost("generate mas --params " + fifo, 20);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("it is a FIFO, not a regular file"));
  EXPECT_TRUE(IsFifo(fifo));
}

// ---- signals ----

// A complete 30-robot, 3-layer network whose players anticipate the exact
// worst cut of 4 links: the first step's branch and bound runs for minutes
// (without a check inside, SIGTERM was still ignored 12 s later).
std::string LongExactSearch(const std::string& dir) {
  const std::string config = dir + "/long.yaml";
  const CommandResult g = RunGig("generate mas --layers 3 --robots 10,10,10 --links complete --budget 4 "
                                 "--attacker jamming-exact --seed 1 -o " + config);
  EXPECT_EQ(g.status, 0) << g.output;
  return config;
}

TEST(RunSignals, SigtermInsideTheExactAttackersSearchStopsTheRunWithinASecond) {
  const std::string dir = TempDir("long-search");
  const std::string config = LongExactSearch(dir);
  GigProcess run({"run", config, "-o", dir + "/out", "-q"});
  // Composed and searching: the first step's worst cut of 4 among 435 links.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_EQ(run.WaitAtMost(0), -1) << "ended before the signal";
  const auto sent = std::chrono::steady_clock::now();
  run.Signal(SIGTERM);
  const int status = run.WaitAtMost(5);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  ASSERT_NE(status, -1) << "still running 5 s after SIGTERM";
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 143);
  EXPECT_LT(seconds, 1.5);
  EXPECT_EQ(Json::parse(Read(dir + "/out/run.json"))["status"], "interrupted");
}

// The handlers are installed before any work: before the plugin indexes or
// the command's file are opened (a signal before the handler ended a run
// without its record, or a plot with its staging folder left behind).
TEST(RunSignals, TheHandlersAreInstalledBeforeAnyFileIsRead) {
  if (std::system("command -v strace > /dev/null 2>&1") != 0) GTEST_SKIP() << "no strace";
  const std::string dir = TempDir("early-handlers");
  const std::string input = dir + "/input.yaml";  // missing: each command fails reading it
  for (const std::string command : {"run", "sweep", "designs", "explore", "verify", "plot", "report"}) {
    const std::string trace = dir + "/" + command + ".trace";
    const std::string cmd = "strace -f -e trace=rt_sigaction,openat -o " + trace + " " + GigProgram() + " " +
                            command + " " + input + " -o " + dir + "/out-" + command + " > /dev/null 2>&1";
    (void)std::system(cmd.c_str());
    std::istringstream lines(Read(trace));
    int line = 0, handler = -1, first_read = -1;
    for (std::string l; std::getline(lines, l); ++line) {
      if (handler < 0 && l.find("rt_sigaction(SIGTERM, {sa_handler=0x") != std::string::npos) handler = line;
      if (first_read < 0 && (l.find(".index.json") != std::string::npos || l.find(input) != std::string::npos))
        first_read = line;
    }
    ASSERT_GE(first_read, 0) << command << ": read neither the plugins nor its file";
    EXPECT_GE(handler, 0) << command << ": no SIGTERM handler";
    EXPECT_LT(handler, first_read) << command << ": the handler comes after work began";
  }
}

// A fake gnuplot that stays until killed, so that gig plot is caught drawing.
std::string SlowGnuplot(const std::string& dir) {
  const std::string path = dir + "/gnuplot";
  std::ofstream(path) << "#!/bin/sh\necho $$ > " << dir << "/gnuplot.pid\nexec sleep 30\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

std::vector<std::string> Staged(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

TEST(PlotSignals, AKilledPlotOrReportRemovesItsStagingFolder) {
  const std::string dir = TempDir("plot-killed");
  const std::string gnuplot = SlowGnuplot(dir);
  for (const std::string command : {"plot", "report"}) {
    fs::remove(dir + "/gnuplot.pid");
    const std::string out = dir + (command == "plot" ? "/figures" : "/report.html");
    ::setenv("GIG_GNUPLOT", gnuplot.c_str(), 1);
    GigProcess plot({command, OneStepRun(), "-o", out});
    ::unsetenv("GIG_GNUPLOT");
    for (int i = 0; i < 500 && !fs::exists(dir + "/gnuplot.pid"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(fs::exists(dir + "/gnuplot.pid")) << command << ": gnuplot never started";
    ASSERT_EQ(Staged(dir).size(), 1u) << command;
    plot.Signal(SIGTERM);
    const int status = plot.WaitAtMost(10);
    ::kill(std::stoi(Read(dir + "/gnuplot.pid")), SIGKILL);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << command << ": " << status;
    EXPECT_EQ(Staged(dir), std::vector<std::string>{}) << command;
    EXPECT_FALSE(fs::exists(out)) << command;
  }
}

TEST(PlotSignals, TheStagingFolderOfAProcessThatIsGoneIsRemovedByTheNextPlot) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string dir = TempDir("plot-stale");
  // A PID that no longer exists: a child that has ended and been reaped.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string stale = dir + "/.figures.tmp-" + std::to_string(gone);
  fs::create_directories(stale + "-2");
  fs::create_directories(stale);
  std::ofstream(stale + "/value.svg") << "half";
  // One of a live process (this one) stays.
  const std::string live = dir + "/.figures.tmp-" + std::to_string(::getpid());
  fs::create_directories(live);
  const CommandResult r = RunGig("plot " + OneStepRun() + " --figures value -o " + dir + "/figures");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Staged(dir), std::vector<std::string>{live});
}

// ---- a full disk: the system's reason ----

TEST(PlotOutput, AFullDiskGivesTheSystemsReason) {
  const std::string dir = TempDir("plot-full") + "/disk";
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=4k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  // Fill it: nothing is left for the staged files.
  {
    std::ofstream fill(dir + "/fill", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 16 && fill; ++i) fill << block;
  }
  const CommandResult plot = RunGig("plot " + OneStepRun() + " -o " + dir + "/figures");
  const CommandResult report = RunGig("report " + OneStepRun() + " -o " + dir + "/report.html");
  ::umount(dir.c_str());
  EXPECT_EQ(plot.status, 1) << plot.output;
  EXPECT_THAT(plot.output, HasSubstr("No space left on device"));
  EXPECT_EQ(report.status, 1) << report.output;
  EXPECT_THAT(report.output, HasSubstr("No space left on device"));
}

}  // namespace
}  // namespace gig::testing
