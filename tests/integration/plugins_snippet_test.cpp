// `gig plugins NAME` ends with an example config section generated from the
// plugin's schema: it must be YAML, put the plugin where its kind goes, list
// every key of the schema and, for plugins without required keys, validate
// against the schema (the same check a run makes) to the defaults.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "gig/slot.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

// The example's YAML: the indented lines after the "Example" heading.
YAML::Node Snippet(const std::string& output) {
  const auto at = output.find("\nExample");
  if (at == std::string::npos) return YAML::Node();
  std::istringstream lines(output.substr(output.find('\n', at + 1) + 1));
  std::string text;
  for (std::string line; std::getline(lines, line);)
    text += (line.size() >= 4 ? line.substr(4) : "") + "\n";
  return YAML::Load(text);
}

// Where a plugin of each kind sits in a document.
YAML::Node Section(const YAML::Node& doc, const std::string& kind) {
  if (kind == kind::kSolver) return doc["solver"];
  if (kind == kind::kGame) return doc["model"];
  if (kind == kind::kConcept) return doc["game"];
  if (kind == kind::kPlayer) return doc["game"]["players"][0];
  if (kind == kind::kFollower) return doc["game"]["players"][0]["anticipates"]["follower"];
  return doc[kind];  // weight
}

TEST(PluginsSnippet, EveryBuiltInPluginGetsASectionOfItsSchemaThatValidates) {
  const Registry& registry = BuiltRegistry();
  ASSERT_GE(registry.List().size(), 7u);
  // List() reads the indexes; Find() loads the library, and with it the schema.
  for (const PluginInfo& listed : registry.List()) {
    const PluginInfo& info = *registry.Find(listed.name);
    SCOPED_TRACE(info.name);
    ASSERT_NE(info.schema, nullptr);
    CommandResult r = RunGig("plugins " + info.name);
    ASSERT_EQ(r.status, 0) << r.output;
    if (info.kind == kind::kProvider) {  // never named alone: its snippet names <name>:<target>
      EXPECT_THAT(r.output, ::testing::HasSubstr("plugin: " + info.name + ":<target>"));
      continue;
    }
    YAML::Node doc;
    ASSERT_NO_THROW(doc = Snippet(r.output)) << r.output;
    ASSERT_TRUE(doc.IsMap()) << r.output;
    const YAML::Node section = Section(doc, info.kind);
    ASSERT_TRUE(section.IsMap()) << r.output;
    const std::string selector = info.kind == kind::kGame      ? "game"
                                 : info.kind == kind::kConcept ? "concept"
                                                               : "plugin";
    EXPECT_EQ(section[selector].as<std::string>(), info.name);
    bool required = false;
    for (const ParamSpec& p : info.schema->specs()) {
      EXPECT_TRUE(section[p.key].IsDefined()) << p.key << " missing in\n" << r.output;
      required = required || p.required;
    }
    if (required || info.kind == kind::kConcept || info.kind == kind::kPlayer) continue;
    // No placeholders: the section is valid as it is, and every value is the default.
    SlotSection slot = ValidateSlot(registry, info.kind, section, "snippet", SourceInfo{}, selector);
    for (const ParamSpec& p : info.schema->specs())
      if (p.default_value && p.slot_kind.empty())
        EXPECT_EQ(EmitYaml(slot.normalized[p.key]), EmitYaml(*p.default_value)) << p.key;
  }
}

TEST(PluginsSnippet, RequiredKeysAreMarkedAndNestedPluginsFilledIn) {
  CommandResult player = RunGig("plugins mas-operator");
  EXPECT_THAT(player.output, ::testing::HasSubstr("controls: [<string>]  # required: "));
  CommandResult game = RunGig("plugins mas-connectivity");
  const YAML::Node doc = Snippet(game.output);
  EXPECT_EQ(doc["model"]["weight"]["plugin"].as<std::string>(), "exponential-decay");
  EXPECT_TRUE(doc["model"]["weight"]["c1"].IsDefined());
  ASSERT_TRUE(doc["model"]["layers"].IsSequence()) << game.output;
  EXPECT_TRUE(doc["model"]["layers"][0]["robots"].IsDefined()) << game.output;
}

}  // namespace
}  // namespace gig::testing
