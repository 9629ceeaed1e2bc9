// A plugin's default section recorded in its index (plugin_index.h,
// "defaults"): a section that names the plugin and nothing else is filled in
// from the index without loading the library, and what it gives is what the
// loaded library's own validation gives; an index whose defaults disagree
// with its library is what `gig plugins --check` reports.
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <fstream>
#include <string>

#include "gig/config.h"
#include "gig/plugin_index.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "registry_test_helpers.h"

namespace gig {
namespace GIG_TEST_LOCAL {

const std::string kPluginDir = fs::canonical(GIG_TEST_PLUGIN_DIR).string();
const std::string kTrapDir = fs::canonical(GIG_TEST_TRAP_PLUGIN_DIR).string();

YAML::Node NameAlone(const std::string& name) {
  YAML::Node node(YAML::NodeType::Map);
  node["plugin"] = name;
  return node;
}

TEST(IndexedDefaultsTest, TheIndexFillsInASectionAsTheLibrarysValidationDoesWithoutLoadingIt) {
  TempDir marker_dir;
  const std::string marker = marker_dir.str() + "/marker";
  ScopedEnv env("GIG_TEST_TRAP_MARKER", marker);
  Registry registry;
  registry.Discover({kPluginDir, kTrapDir});
  for (const auto& [name, kind] : {std::pair<std::string, std::string>{"test-echo-solver", "solver"},
                                   {"test-trap-widget", "widget"}}) {
    const YAML::Node indexed = IndexedDefaultSection(registry, kind, NameAlone(name));
    ASSERT_TRUE(indexed) << name;
    EXPECT_FALSE(fs::exists(marker)) << "reading " << name << "'s defaults loaded the trap library";
    // The library's own validation, the library loaded for it.
    const SlotSection slot = ValidateSlot(registry, kind, NameAlone(name), "x", SourceInfo{});
    EXPECT_EQ(ToJson(indexed), ToJson(slot.normalized)) << name;
    EXPECT_EQ(EmitYaml(indexed), EmitYaml(slot.normalized)) << name;
  }
  EXPECT_TRUE(fs::exists(marker)) << "the trap library was never loaded: the check proves nothing";
  // The echo solver's two keys with their defaults, after the name.
  EXPECT_EQ(EmitYaml(IndexedDefaultSection(registry, "solver", NameAlone("test-echo-solver"))),
            "plugin: test-echo-solver\nscale: 1\niterations: 1\n");
}

TEST(IndexedDefaultsTest, ASectionWithOtherKeysOrOfAnotherKindIsLeftToTheLibrary) {
  Registry registry;
  registry.Discover({kPluginDir});
  YAML::Node with_option = NameAlone("test-echo-solver");
  with_option["scale"] = 2.0;
  EXPECT_FALSE(IndexedDefaultSection(registry, "solver", with_option));
  EXPECT_FALSE(IndexedDefaultSection(registry, "widget", NameAlone("test-echo-solver")));
  EXPECT_FALSE(IndexedDefaultSection(registry, "solver", NameAlone("no-such-solver")));
  // So the errors are the library's, as before: a wrong kind names the kind.
  EXPECT_THROW(ValidateSlot(registry, "widget", NameAlone("test-echo-solver"), "x", SourceInfo{}),
               ConfigError);
}

TEST(IndexedDefaultsTest, DefaultsDisagreeingWithTheLibraryAreReportedByTheFullCheckOnly) {
  TempDir dir;
  const std::string copy = dir.str() + "/libgig-test-good.so";
  fs::copy_file(kPluginDir + "/libgig-test-good.so", copy);
  PluginIndex index = ReadPluginIndex(kPluginDir + "/libgig-test-good.index.json");
  ASSERT_EQ(index.plugins.at(0).name, "test-echo-solver");
  ASSERT_FALSE(index.plugins[0].defaults.empty());
  index.plugins[0].defaults = "plugin: test-echo-solver\nscale: 3\niterations: 1\n";
  const std::string index_path = dir.str() + "/libgig-test-good.index.json";
  WritePluginIndex(index, index_path);
  EXPECT_EQ(ReadPluginIndex(index_path).plugins[0].defaults, index.plugins[0].defaults);

  Registry registry;
  registry.Discover({dir.str()});
  // Loading checks what loading needs (names, versions), not the defaults ...
  EXPECT_NO_THROW(registry.Require("test-echo-solver", "solver", "solver.plugin"));
  // ... `gig plugins --check` checks them too.
  const std::vector<std::string> failures = registry.LoadAll();
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0], index_path + " does not match the manifest of " + copy +
                             ": the index lists plugin 'test-echo-solver' with other defaults than "
                             "the library's (its section {plugin: test-echo-solver} as validation "
                             "fills it in); rebuild the plugin (gig_add_plugin writes its index)");
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig
