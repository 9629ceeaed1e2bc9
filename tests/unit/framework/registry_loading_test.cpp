// What the registry loads: nothing at discovery (index files only), the one
// library asked for, never a library without an index, and never a file whose
// ELF headers claim more than the file holds (dlopen would map it and the
// first access past its end would raise SIGBUS).
#include <elf.h>
#include <gtest/gtest.h>
#include <link.h>

#include <boost/filesystem.hpp>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gig/plugin_index.h"
#include "gig/registry.h"
#include "registry_test_helpers.h"

namespace gig {
namespace GIG_TEST_LOCAL {

const std::string kPluginDir = fs::canonical(GIG_TEST_PLUGIN_DIR).string();
const std::string kTrapDir = fs::canonical(GIG_TEST_TRAP_PLUGIN_DIR).string();
const std::string kTrapLib = kTrapDir + "/libgig-test-trap.so";

std::string Lib(const std::string& name) { return kPluginDir + "/libgig-" + name + ".so"; }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The trap library's constructor writes this file when it is loaded.
class TrapMarker {
 public:
  TrapMarker() : env_("GIG_TEST_TRAP_MARKER", dir_.str() + "/marker") {}
  bool written() const { return fs::exists(dir_.str() + "/marker"); }

 private:
  TempDir dir_;
  ScopedEnv env_;
};

TEST(RegistryLoadingTest, TheBuiltIndexListsWhatTheManifestDeclares) {
  // good.cpp declares test-echo-solver (solver 1.0.0) and test-widget
  // (widget 0.1.0); the index gig_add_plugin wrote at build time says so.
  PluginIndex index = ReadPluginIndex(kPluginDir + "/libgig-test-good.index.json");
  EXPECT_EQ(index.library, "libgig-test-good.so");
  EXPECT_EQ(index.abi, GIG_FRAMEWORK_ABI_VERSION);
  ASSERT_EQ(index.plugins.size(), 2u);
  EXPECT_EQ(index.plugins[0].name, "test-echo-solver");
  EXPECT_EQ(index.plugins[0].kind, "solver");
  EXPECT_EQ(index.plugins[0].version, "1.0.0");
  EXPECT_EQ(index.plugins[0].interface_version, interface_version::kSolver);
  EXPECT_EQ(index.plugins[1].name, "test-widget");
  EXPECT_EQ(index.plugins[1].kind, "widget");
}

TEST(RegistryLoadingTest, DiscoverLoadsNoLibraryAndFindLoadsOnlyTheOneAskedFor) {
  TrapMarker marker;
  Registry registry;
  registry.Discover({kPluginDir, kTrapDir});
  // Listed from the indexes...
  std::vector<std::string> names;
  for (const PluginInfo& info : registry.List()) names.push_back(info.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "test-trap-widget"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "test-echo-solver"), names.end());
  // ...with nothing loaded.
  EXPECT_TRUE(registry.LoadedLibraries().empty())
      << ::testing::PrintToString(registry.LoadedLibraries());
  EXPECT_FALSE(InLinkMap("libgig-test-trap.so"));
  EXPECT_FALSE(InLinkMap("libgig-test-good.so"));
  EXPECT_FALSE(marker.written());

  const PluginInfo* echo = registry.Find("test-echo-solver");
  ASSERT_NE(echo, nullptr);
  ASSERT_NE(echo->schema, nullptr);
  EXPECT_EQ(registry.LoadedLibraries(), std::vector<std::string>{Lib("test-good")});
  EXPECT_FALSE(InLinkMap("libgig-test-trap.so"));
  EXPECT_FALSE(marker.written());

  // The trap works: asked for, it is loaded and says so.
  EXPECT_EQ(registry.Require("test-trap-widget", "widget", "x").name, "test-trap-widget");
  EXPECT_TRUE(marker.written());
}

TEST(RegistryLoadingTest, LibraryWithoutAnIndexIsSkippedNamingItAndNeverLoaded) {
  TrapMarker marker;
  TempDir dir;
  const std::string copy = dir.str() + "/libgig-unindexed.so";
  fs::copy_file(kTrapLib, copy);
  Registry registry;
  registry.Discover({dir.str()});
  ASSERT_EQ(registry.problems().size(), 1u) << ::testing::PrintToString(registry.problems());
  EXPECT_EQ(registry.problems()[0], copy + " has no index file " + dir.str() +
                                        "/libgig-unindexed.index.json: skipped, not loaded "
                                        "(gig_add_plugin writes the index when it builds the "
                                        "library)");
  EXPECT_TRUE(registry.List().empty());
  EXPECT_FALSE(InLinkMap("libgig-unindexed.so"));
  EXPECT_FALSE(marker.written());
}

TEST(RegistryLoadingTest, UnreadableIndexIsAProblemNamingItAndTheLibraryIsNotLoaded) {
  TrapMarker marker;
  TempDir dir;
  fs::copy_file(kTrapLib, dir.str() + "/libgig-test-trap.so");
  const std::string index = dir.str() + "/libgig-test-trap.index.json";
  WriteFile(index, "{\"gig_plugin_index\": " + std::to_string(kPluginIndexFormat) + ", \"library\": ");
  Registry registry;
  registry.Discover({dir.str()});
  ASSERT_EQ(registry.problems().size(), 1u) << ::testing::PrintToString(registry.problems());
  EXPECT_TRUE(Contains(registry.problems()[0], index + ": not a valid plugin index (invalid JSON"))
      << registry.problems()[0];
  EXPECT_TRUE(registry.List().empty());
  EXPECT_FALSE(marker.written());
}

// A copy of libgig-test-good.so in a folder of its own, with `index` beside it.
std::string GoodCopyWithIndex(const TempDir& dir, const std::string& index) {
  const std::string copy = dir.str() + "/libgig-test-good.so";
  fs::copy_file(Lib("test-good"), copy);
  WriteFile(dir.str() + "/libgig-test-good.index.json", index);
  return copy;
}

const std::string kGoodIndexHead = R"({"gig_plugin_index": )" +
                                   std::to_string(kPluginIndexFormat) +
                                   R"(, "library": "libgig-test-good.so", "abi": )";

// The summaries good.cpp gives its plugins (an index must repeat them).
std::string SummaryOf(const std::string& name) {
  return name == "test-echo-solver" ? "returns scale times the objective vector (tests only)"
                                    : "a plugin of a kind the framework does not know";
}

std::string Plugin(const std::string& name, const std::string& kind, const std::string& version) {
  return R"({"name": ")" + name + R"(", "kind": ")" + kind + R"(", "version": ")" + version +
         R"(", "interface": )" + std::to_string(interface_version::Of(kind)) +
         R"(, "summary": ")" + SummaryOf(name) + R"("})";
}

TEST(RegistryLoadingTest, IndexDisagreeingWithTheManifestIsAnErrorNamingTheIndex) {
  TempDir dir;
  const std::string copy = GoodCopyWithIndex(
      dir, kGoodIndexHead + std::to_string(GIG_FRAMEWORK_ABI_VERSION) + R"(, "plugins": [)" +
               Plugin("test-echo-solver", "solver", "9.9.9") + ", " +
               Plugin("test-widget", "widget", "0.1.0") + "]}");
  const std::string index = dir.str() + "/libgig-test-good.index.json";
  Registry registry;
  registry.Discover({dir.str()});
  EXPECT_TRUE(registry.problems().empty()) << ::testing::PrintToString(registry.problems());
  const std::string expected =
      index + " does not match the manifest of " + copy +
      ": the index lists plugin 'test-echo-solver' version 9.9.9, the library's is 1.0.0; "
      "rebuild the plugin (gig_add_plugin writes its index)";
  try {
    registry.Require("test-echo-solver", "solver", "solver.plugin");
    ADD_FAILURE() << "a library that contradicts its index was used";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  // Asked again (another plugin of it, or --check): the same error.
  EXPECT_THROW(registry.Find("test-widget"), PluginError);
  EXPECT_EQ(registry.LoadAll(), std::vector<std::string>{expected});
}

TEST(RegistryLoadingTest, PluginTheIndexDoesNotListIsAnErrorNamingTheIndex) {
  TempDir dir;
  const std::string copy = GoodCopyWithIndex(
      dir, kGoodIndexHead + std::to_string(GIG_FRAMEWORK_ABI_VERSION) + R"(, "plugins": [)" +
               Plugin("test-echo-solver", "solver", "1.0.0") + "]}");
  Registry registry;
  registry.Discover({dir.str()});
  EXPECT_EQ(registry.Find("test-widget"), nullptr);  // not indexed, so unknown
  try {
    registry.Find("test-echo-solver");
    ADD_FAILURE();
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.str() + "/libgig-test-good.index.json does not match the manifest of " + copy +
                  ": the library has plugin 'test-widget', which the index does not list; "
                  "rebuild the plugin (gig_add_plugin writes its index)");
  }
}

TEST(RegistryLoadingTest, IndexOfAnotherAbiIsRefusedWithoutLoadingNamingBothVersions) {
  TrapMarker marker;
  TempDir dir;
  fs::copy_file(kTrapLib, dir.str() + "/libgig-test-trap.so");
  WriteFile(dir.str() + "/libgig-test-trap.index.json",
            R"({"gig_plugin_index": )" + std::to_string(kPluginIndexFormat) +
                R"(, "library": "libgig-test-trap.so", "abi": 7, "plugins": [)"
                R"({"name": "test-trap-widget", "kind": "widget", "version": "1.0.0", "interface": 0}]})");
  Registry registry;
  registry.Discover({dir.str()});
  ASSERT_EQ(registry.problems().size(), 1u);
  EXPECT_EQ(registry.problems()[0],
            dir.str() + "/libgig-test-trap.so was built for gig framework ABI 7, this gig has ABI " +
                std::to_string(GIG_FRAMEWORK_ABI_VERSION) +
                ": rebuild the plugin against this gig (its index " + dir.str() +
                "/libgig-test-trap.index.json says so; not loaded)");
  EXPECT_EQ(registry.Find("test-trap-widget"), nullptr);
  EXPECT_FALSE(marker.written());
}

TEST(RegistryLoadingTest, RelativeGigPluginPathEntryIsResolvedAgainstTheWorkingDirectoryWithANote) {
  ScopedEnv env("GIG_PLUGIN_PATH", "::some/plugins:");
  std::vector<std::string> notes;
  std::vector<std::string> path = Registry::DefaultSearchPath(&notes);
  const std::string resolved = (fs::current_path() / "some/plugins").string();
  EXPECT_NE(std::find(path.begin(), path.end(), resolved), path.end())
      << ::testing::PrintToString(path);
  // Empty entries are ignored: never the working directory itself.
  EXPECT_EQ(std::find(path.begin(), path.end(), fs::current_path().string()), path.end())
      << ::testing::PrintToString(path);
  EXPECT_EQ(notes, std::vector<std::string>{"GIG_PLUGIN_PATH entry 'some/plugins' is relative: "
                                            "resolved against the working directory as " +
                                            resolved});
}

// The lengths to cut a real plugin at: empty, inside the ELF header, inside
// the program header table, in the middle of the last loaded segment.
std::vector<std::size_t> TruncationLengths(const std::string& image) {
  ElfW(Ehdr) header;
  std::memcpy(&header, image.data(), sizeof header);
  std::size_t mid_segment = 0;
  for (int i = 0; i < header.e_phnum; ++i) {
    ElfW(Phdr) segment;
    std::memcpy(&segment, image.data() + header.e_phoff + i * sizeof segment, sizeof segment);
    if (segment.p_type == PT_LOAD && segment.p_filesz > 0)
      mid_segment = segment.p_offset + segment.p_filesz / 2;
  }
  return {0, 4, sizeof header / 2, header.e_phoff + sizeof(ElfW(Phdr)) + 3, mid_segment};
}

TEST(RegistryLoadingTest, TruncatedPluginIsRefusedBeforeDlopenNamingTheFile) {
  const std::string image = ReadFile(Lib("test-good"));
  ASSERT_GT(image.size(), sizeof(ElfW(Ehdr)));
  TempDir dir;
  for (std::size_t length : TruncationLengths(image)) {
    ASSERT_LT(length, image.size());
    const std::string path = dir.str() + "/libgig-cut-" + std::to_string(length) + ".so";
    WriteFile(path, image.substr(0, length));
    Registry registry;
    try {
      registry.LoadLibrary(path);
      ADD_FAILURE() << "a plugin cut at " << length << " bytes was loaded";
    } catch (const PluginError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(Contains(what, "cannot load plugin library " + path + ": ")) << what;
      EXPECT_TRUE(Contains(what, length == 0 ? "the file is empty" : "truncated")) << what;
    }
  }
}

// Each interface has its own version: a plugin built against an older
// follower interface is refused, from its index and without loading, while
// the other plugins of its library stay usable.
TEST(RegistryLoadingTest, PluginOfAnOlderInterfaceAloneIsRefusedNamingTheInterface) {
  const std::string dir = fs::canonical(GIG_TEST_STALE_PLUGIN_DIR).string();
  Registry registry;
  registry.Discover({dir});
  ASSERT_EQ(registry.problems().size(), 1u) << ::testing::PrintToString(registry.problems());
  EXPECT_EQ(registry.problems()[0],
            "plugin 'test-stale-follower' was built against version " +
                std::to_string(interface_version::kFollower - 1) +
                " of gig's follower interface, this gig has version " +
                std::to_string(interface_version::kFollower) +
                ": rebuild it against this gig (" + dir +
                "/libgig-test-stale-interface.so, as its index says; not usable)");
  EXPECT_THROW(registry.Require("test-stale-follower", "follower", "follower.plugin"), ConfigError);
  const PluginInfo* widget = registry.Find("test-current-widget");
  ASSERT_NE(widget, nullptr);
  EXPECT_EQ(widget->kind, "widget");
}

}  // namespace
}  // namespace gig
