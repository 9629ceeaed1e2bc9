// `gig run`'s progress display: on a terminal (a pseudo-terminal made by
// `script`) one line redrawn in place with step k/max, λ₂, λ₂ under attack,
// elapsed and estimated time; piped or with --quiet, nothing but the summary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using ::testing::Not;

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// Runs gig with stdout on a pseudo-terminal; returns what the terminal got.
CommandResult RunOnTerminal(const std::string& args) {
  const std::string gig = std::string(GIG_BINARY_DIR) + "/bin/gig " + args;
  const std::string cmd = "script -qec '" + gig + "' /dev/null 2>&1";
  CommandResult r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf;
  while (pipe && std::fgets(buf.data(), buf.size(), pipe.get())) r.output += buf.data();
  const int raw = pclose(pipe.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

bool HaveScript() { return std::system("command -v script >/dev/null 2>&1") == 0; }

TEST(Progress, OnATerminalOneLineRedrawsInPlacePerStep) {
  if (!HaveScript()) GTEST_SKIP() << "`script` (util-linux) not found: cannot make a pseudo-terminal";
  const std::string out = TempDir("progress-tty");
  const CommandResult r = RunOnTerminal("run -o " + out + " --set game.schedule.max_steps=5");
  ASSERT_EQ(r.status, 0) << r.output;
  // Steps 0..5, each drawn over the previous line, then the line is cleared.
  for (int k = 0; k <= 5; ++k) EXPECT_THAT(r.output, HasSubstr("\r\033[Kstep " + std::to_string(k) + "/5  λ₂ "));
  EXPECT_EQ(Count(r.output, "\r\033[K"), 6 + 1);
  EXPECT_TRUE(std::regex_search(r.output, std::regex("step 3/5  λ₂ [0-9.]+  follower [0-9.]+  elapsed [0-9.]+ s  ETA [0-9.]+ s")))
      << r.output;
  EXPECT_THAT(r.output, HasSubstr("steps: 5 (step limit)"));
}

TEST(Progress, PipedOrQuietPrintsNothingButTheSummary) {
  const std::string out = TempDir("progress-pipe");
  const CommandResult piped = RunGig("run -o " + out + " --set game.schedule.max_steps=3");
  ASSERT_EQ(piped.status, 0) << piped.output;
  EXPECT_THAT(piped.output, Not(HasSubstr("\r")));
  EXPECT_THAT(piped.output, Not(HasSubstr("step 1")));
  EXPECT_EQ(piped.output.rfind("steps: 3 (step limit)\n", 0), 0u) << piped.output;  // the summary comes first
  if (!HaveScript()) GTEST_SKIP() << "`script` (util-linux) not found: --quiet on a terminal not checked";
  const CommandResult quiet = RunOnTerminal("run -q -o " + out + " --set game.schedule.max_steps=3");
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_THAT(quiet.output, Not(HasSubstr("\033[K")));
  EXPECT_THAT(quiet.output, Not(HasSubstr("step 1")));
  EXPECT_THAT(quiet.output, HasSubstr("steps: 3 (step limit)"));
}

TEST(Progress, LogLevelInfoReportsEveryUpdateAndRejectsUnknownLevels) {
  const std::string out = TempDir("progress-log");
  const CommandResult info = RunGig("run -o " + out + " --set game.schedule.max_steps=4 --log-level info");
  ASSERT_EQ(info.status, 0) << info.output;
  // Case 1: P1 updates every 2 steps, P2 every 4: steps 2 and 4 for P1, step 4 for P2.
  EXPECT_TRUE(std::regex_search(info.output, std::regex("step 2: P1 updated \\(optimal")));
  EXPECT_TRUE(std::regex_search(info.output, std::regex("step 4: P2 updated \\(optimal")));
  EXPECT_EQ(Count(info.output, " updated ("), 3) << info.output;
  const CommandResult warning = RunGig("run -o " + out + " --set game.schedule.max_steps=4");
  EXPECT_THAT(warning.output, Not(HasSubstr(" updated (")));
  const CommandResult bad = RunGig("run -o " + out + "/x --log-level loud");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("--log-level: expected error, warning, info or debug, got 'loud'"));
}

}  // namespace
}  // namespace gig::testing
