// What `gig run` and `gig plugins` load. A trap plugin library (its
// constructor writes the file GIG_TEST_TRAP_MARKER names) on GIG_PLUGIN_PATH
// must stay unloaded unless a config or a command names its plugin; a
// truncated plugin is refused with a message naming it, not a SIGBUS.
#include <elf.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <link.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "gig/plugin.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kTestPlugins = fs::canonical(GIG_TEST_PLUGIN_DIR).string();
const std::string kTrapPlugins = fs::canonical(GIG_TEST_TRAP_PLUGIN_DIR).string();

std::string Case1OneStep(const std::string& out) {
  return "run " + ExamplePath("paper/case1.yaml") + " -o " + out +
         " --set game.schedule.max_steps=1";
}

TEST(PluginLoadingCli, RunLoadsNoLibraryTheConfigDoesNotName) {
  const std::string dir = TempDir("loading-trap-run");
  const std::string marker = dir + "/marker";
  const std::string env = "GIG_PLUGIN_PATH=" + kTrapPlugins + " GIG_TEST_TRAP_MARKER=" + marker;
  CommandResult r = RunGig(Case1OneStep(dir + "/out") + " --log-level info", env);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(marker)) << "gig run loaded libgig-test-trap.so:\n" << r.output;
  // It says what it loaded: the libraries of the plugins case 1 names.
  EXPECT_THAT(r.output, HasSubstr("loaded plugin library "));
  EXPECT_THAT(r.output, HasSubstr("/libgig-mas-connectivity.so\n"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("libgig-test-trap.so")));

  r = RunGig("plugins", env);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("test-trap-widget"));
  EXPECT_FALSE(fs::exists(marker)) << "gig plugins loaded libgig-test-trap.so";

  // Described, it is loaded: the trap works.
  r = RunGig("plugins test-trap-widget", env);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(marker)) << r.output;
}

TEST(PluginLoadingCli, RunWarnsAboutLibrariesItCannotUseWithoutLoadingThem) {
  const std::string dir = TempDir("loading-warn-run");
  CommandResult r = RunGig(Case1OneStep(dir + "/out"), "GIG_PLUGIN_PATH=" + kTestPlugins);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("gig run: warning: " + kTestPlugins +
                                  "/libgig-test-wrong-abi.so was built for gig framework ABI 999"));
  EXPECT_THAT(r.output, HasSubstr("gig run: warning: " + kTestPlugins +
                                  "/libgig-test-not-a-plugin.so has no index file"));
}

TEST(PluginLoadingCli, CheckLoadsEveryLibraryAndReportsEachProblem) {
  CommandResult r = RunGig("plugins --check", "GIG_PLUGIN_PATH=" + kTestPlugins);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(kTestPlugins + "/libgig-test-kind-mismatch.so: plugin "
                                  "'test-kind-mismatch' is a solver plugin, but the library was "
                                  "built with gig_add_plugin(KIND follower)"));
  EXPECT_THAT(r.output, HasSubstr(kTestPlugins + "/libgig-test-wrong-abi.so was built for gig "
                                  "framework ABI 999"));
  EXPECT_THAT(r.output, HasSubstr(kTestPlugins + "/libgig-test-not-a-plugin.so has no index file"));
  EXPECT_THAT(r.output, HasSubstr(", 3 problems\n"));

  // The built-in libraries alone check out.
  r = RunGig("plugins --check", "GIG_PLUGIN_PATH=");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(", 0 problems\n"));
}

// A copy of libgig-test-good.so cut in the middle of its last loaded
// segment, with the index of the whole library beside it.
std::string TruncatedGoodPlugin(const std::string& dir) {
  const std::string source = kTestPlugins + "/libgig-test-good.so";
  std::ifstream in(source, std::ios::binary);
  const std::string image((std::istreambuf_iterator<char>(in)), {});
  ElfW(Ehdr) header;
  std::memcpy(&header, image.data(), sizeof header);
  std::size_t cut = 0;
  for (int i = 0; i < header.e_phnum; ++i) {
    ElfW(Phdr) segment;
    std::memcpy(&segment, image.data() + header.e_phoff + i * sizeof segment, sizeof segment);
    if (segment.p_type == PT_LOAD && segment.p_filesz > 0) cut = segment.p_offset + segment.p_filesz / 2;
  }
  const std::string path = dir + "/libgig-test-good.so";
  std::ofstream(path, std::ios::binary) << image.substr(0, cut);
  fs::copy_file(kTestPlugins + "/libgig-test-good.index.json", dir + "/libgig-test-good.index.json");
  return path;
}

TEST(PluginLoadingCli, TruncatedPluginIsRefusedNamingTheFileByRunAndPlugins) {
  const std::string dir = TempDir("loading-truncated");
  const std::string plugins = dir + "/plugins";
  fs::create_directories(plugins);
  const std::string path = TruncatedGoodPlugin(plugins);
  const std::string env = "GIG_PLUGIN_PATH=" + plugins;
  const std::string refused = "cannot load plugin library " + path + ": truncated: ";

  CommandResult r = RunGig(Case1OneStep(dir + "/out") + " --set solver.plugin=test-echo-solver", env);
  EXPECT_EQ(r.status, 2) << r.output;  // not killed by a signal (status -1)
  EXPECT_THAT(r.output, HasSubstr(refused));
  EXPECT_FALSE(fs::exists(dir + "/out"));

  r = RunGig("plugins test-echo-solver", env);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(refused));

  r = RunGig("plugins --check", env);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(refused));
}

}  // namespace
}  // namespace gig::testing
