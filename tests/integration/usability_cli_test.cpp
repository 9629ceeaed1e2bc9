// What a new user expects of the command line: the config as run without
// running it (`gig config`), deleting a key (`--unset`), readable bounds and
// a hint where out-of-tree plugins are found.
#include <gtest/gtest.h>

#include <fstream>

#include "gig/engine.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

TEST(ConfigCommand, PrintsTheConfigAsRunWhichComposesToItself) {
  const std::string dir = TempDir("gig-config");
  const CommandResult r = RunGig("config " + ExamplePath("paper/case1.yaml") +
                                 " --set game.schedule.max_steps=9 --unset solver");
  ASSERT_EQ(r.status, 0) << r.output;
  {
    std::ofstream(dir + "/as_run.yaml") << r.output;
  }
  // Composing what it printed gives the same config as run as composing the
  // original with the same edits: every default was filled in, nothing lost.
  Document original = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(original, "game.schedule.max_steps=9");
  RemoveKey(original, "solver");
  const Json expected = Compose(BuiltRegistry(), original).config;
  const Json printed = Compose(BuiltRegistry(), LoadDocumentFile(dir + "/as_run.yaml")).config;
  EXPECT_EQ(printed, expected);
  EXPECT_EQ(printed["game"]["schedule"]["max_steps"], 9);
  EXPECT_EQ(printed["solver"]["plugin"], "auto");  // the conic family's default
  std::filesystem::remove_all(dir);
}

TEST(ConfigCommand, ABadConfigIsExit2WithTheKey) {
  const CommandResult r = RunGig("config " + ExamplePath("paper/case1.yaml") +
                                 " --set game.players[0].max_move=-1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("game.players[0].max_move"), std::string::npos) << r.output;
}

TEST(UnsetOption, RemovesAKeyBeforeTheRun) {
  const std::string dir = TempDir("gig-unset");
  const CommandResult r =
      RunGig("run " + ExamplePath("paper/case3_naive.yaml") +
             " --unset assess --set game.schedule.max_steps=2 -q -o " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir + "/run.json");
  const Json run = Json::parse(in);
  EXPECT_FALSE(run["config"].contains("assess"));
  EXPECT_FALSE(run["summary"].contains("follower_value"));  // nobody is assessed any more
  const CommandResult bad = RunGig("run " + ExamplePath("paper/case1.yaml") + " --unset nothing.here -o " + dir);
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--unset nothing.here"), std::string::npos) << bad.output;
  std::filesystem::remove_all(dir);
}

TEST(PluginsCommand, BoundsReadAsAUserWouldWriteThem) {
  const CommandResult r = RunGig("plugins jamming-exact");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("budget  int in [1, inf)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("1.000000"), std::string::npos) << r.output;
}

TEST(PluginsCommand, PlayerSnippetsShowTheFrameworkKeys) {
  const CommandResult r = RunGig("plugins mas-operator");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("period: 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("anticipates: none"), std::string::npos) << r.output;
}

TEST(PluginsCommand, AnUnknownPluginPointsToGigPluginPath) {
  const CommandResult r = RunGig("plugins no-such-plugin-anywhere");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("GIG_PLUGIN_PATH"), std::string::npos) << r.output;
}

// Case 1 with ψ = 4: every UGV has at most 4 unprotected links (ugv.1: two
// in its layer, one to each UAV), so the exact attacker can isolate it
// whatever the operators do: the robust λ₂ is 0 at every solve, and `gig run`
// says that the moves mean nothing. With ψ = 1 it says nothing of the kind.
TEST(DegenerateValues, AnAttackerThatCanAlwaysDisconnectIsSaid) {
  const std::string dir = TempDir("gig-degenerate");
  const std::string sets = " --set game.schedule.max_steps=4"
                           " --set game.players[0].anticipates.follower.budget=4"
                           " --set game.players[1].anticipates.follower.budget=4";
  const CommandResult r = RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + dir + "/four" + sets);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* player : {"P1", "P2"})
    EXPECT_NE(r.output.find(std::string("warning: player '") + player + "': at every one of its"),
              std::string::npos)
        << player << "\n" << r.output;
  EXPECT_NE(r.output.find("disconnect the network whatever its robots do"), std::string::npos) << r.output;
  const CommandResult one = RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + dir +
                                   "/one --set game.schedule.max_steps=4");
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_EQ(one.output.find("disconnect the network"), std::string::npos) << one.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
