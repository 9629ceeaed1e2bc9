// docs/config.md is checked against the plugins' own schemas: every
// parameter of every built-in plugin, and every framework-owned key, is
// documented in a table row of the plugin's section.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "gig/engine.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

std::string ConfigDoc() {
  std::ifstream in(std::string(GIG_SOURCE_DIR) + "/docs/config.md");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A key is documented by its own row (| `key` |) or, for a section, by rows
// of its nested keys (| `key.sub` |).
void ExpectDocumented(const std::string& doc, const Schema& schema, const std::string& where,
                      const std::string& prefix = "") {
  for (const auto& spec : schema.specs()) {
    const std::string key = prefix + spec.key;
    const bool own_row = doc.find("| `" + key + "` |") != std::string::npos;
    const bool nested_rows = spec.element && doc.find("| `" + key + ".") != std::string::npos;
    EXPECT_TRUE(own_row || nested_rows)
        << "docs/config.md has no table row for key '" << key << "' of " << where;
    if (spec.element) ExpectDocumented(doc, *spec.element, where, own_row ? "" : key + ".");
  }
}

TEST(ConfigDoc, DocumentsEveryParameterOfEveryBuiltInPlugin) {
  const std::string doc = ConfigDoc();
  ASSERT_FALSE(doc.empty());
  // List() reads the indexes; Find() loads the library, and with it the schema.
  for (const auto& listed : BuiltRegistry().List()) {
    const PluginInfo& info = *BuiltRegistry().Find(listed.name);
    EXPECT_NE(doc.find("plugin `" + info.name + "`)"), std::string::npos)
        << "docs/config.md has no section for plugin " << info.name;
    ASSERT_NE(info.schema, nullptr) << info.name;
    ExpectDocumented(doc, *info.schema, info.name);
  }
}

TEST(ConfigDoc, DocumentsTheTopLevelSections) {
  ExpectDocumented(ConfigDoc(), TopLevelSchema(), "the top level");
}

}  // namespace
}  // namespace gig::testing
