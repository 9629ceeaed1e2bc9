// `gig run` with a broken plugin: a plugin whose manifest declares a kind it
// does not implement, one built against another gig ABI, one whose factory
// throws. Each is bad input (exit status 2, nothing written) with a message
// that names the plugin's file and says what to do. The broken plugins are
// the test-only libraries of tests/plugins, put on GIG_PLUGIN_PATH.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

// `gig plugins --check` opens the solver engines too (a solve opens them
// only when it first needs one): an engine file cut short beside a plugin
// folder is a problem naming the file; the build's own engines load.
TEST(PluginErrorsCli, CheckOpensTheSolverEnginesAndNamesABrokenOne) {
  const fs::path root = TempDir("plugin-errors-engines");
  fs::create_directories(root / "plugins");
  fs::create_directories(root / "engines");
  for (const char* file : {"libgig-test-good.so", "libgig-test-good.index.json"})
    fs::copy_file(kTestPlugins + "/" + file, root / "plugins" / file, fs::copy_options::overwrite_existing);
  const std::string env = "GIG_PLUGIN_PATH=" + (root / "plugins").string();
  const CommandResult fine = RunGig("plugins --check", env);
  EXPECT_EQ(fine.status, 0) << fine.output;
  EXPECT_THAT(fine.output, ::testing::Not(HasSubstr("solver engine")));

  // The first 200 bytes of a real library: an ELF header whose sections end past the file.
  std::ifstream in(Lib("test-good"), std::ios::binary);
  std::string head(200, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  std::ofstream((root / "engines" / "libgig-cut-short-engine.so").string(), std::ios::binary) << head;
  const CommandResult broken = RunGig("plugins --check", env);
  EXPECT_EQ(broken.status, 1) << broken.output;
  EXPECT_THAT(broken.output, HasSubstr("cannot load the solver engine " +
                                       fs::weakly_canonical(root / "engines").string() +
                                       "/libgig-cut-short-engine.so"));
}

}  // namespace
}  // namespace gig::testing
