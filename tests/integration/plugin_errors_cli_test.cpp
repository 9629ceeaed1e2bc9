// `gig run` with a broken plugin: a plugin whose manifest declares a kind it
// does not implement, one built against another gig ABI, one whose factory
// throws. Each is bad input (exit status 2, nothing written) with a message
// that names the plugin's file and says what to do. The broken plugins are
// the test-only libraries of tests/plugins, put on GIG_PLUGIN_PATH.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "gig/plugin.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kTestPlugins = fs::canonical(GIG_TEST_PLUGIN_DIR).string();

std::string Lib(const std::string& name) { return kTestPlugins + "/libgig-" + name + ".so"; }

// Runs case 1 with `solver.plugin` set to `solver` and the test plugins on
// the search path.
CommandResult RunCase1WithSolver(const std::string& solver, const std::string& out) {
  return RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + out +
                    " --set solver.plugin=" + solver + " --set game.schedule.max_steps=1",
                "GIG_PLUGIN_PATH=" + kTestPlugins);
}

TEST(PluginErrorsCli, ManifestDeclaringAKindItDoesNotMakeIsRefusedNamingTheFile) {
  const std::string out = TempDir("plugin-errors-out-wrong-kind") + "/out";
  CommandResult r = RunCase1WithSolver("test-wrong-kind", out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("plugin 'test-wrong-kind' (" + Lib("test-wrong-kind") +
                                  ") declares kind 'solver' but its factory made an object "
                                  "that is not a solver: fix the plugin's manifest"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(PluginErrorsCli, ManifestContradictingTheBuiltKindIsRefusedAtLoad) {
  const std::string out = TempDir("plugin-errors-out-kind-mismatch") + "/out";
  CommandResult r = RunCase1WithSolver("test-kind-mismatch", out);
  EXPECT_EQ(r.status, 2) << r.output;
  // Its index names it; its library is refused when the config asks for it.
  EXPECT_THAT(r.output, HasSubstr("plugin error: " + Lib("test-kind-mismatch") +
                                  ": plugin 'test-kind-mismatch' is a solver plugin, but the "
                                  "library was built with gig_add_plugin(KIND follower)"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(PluginErrorsCli, PluginOfAnotherAbiIsRefusedSayingRebuildIt) {
  const std::string out = TempDir("plugin-errors-out-abi") + "/out";
  CommandResult r = RunCase1WithSolver("test-wrong-abi-solver", out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(Lib("test-wrong-abi") + " was built for gig framework ABI 999, "
                                  "this gig has ABI " +
                                  std::to_string(GIG_FRAMEWORK_ABI_VERSION) +
                                  ": rebuild the plugin against this gig"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(PluginErrorsCli, FactoryThatThrowsIsReportedWithThePluginFileAndItsMessage) {
  const std::string out = TempDir("plugin-errors-out-throwing") + "/out";
  CommandResult r = RunCase1WithSolver("test-throwing", out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("plugin error: plugin 'test-throwing' (" + Lib("test-throwing") +
                                  ") failed to create: boom (its factory threw; `gig plugins "
                                  "test-throwing` shows the parameters it takes)"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace gig::testing
