// Plugin providers (gig/provider.h): names "<prefix>:<target>" resolved on
// demand by the provider plugin of that prefix, once per name.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "gig/error.h"
#include "gig/params.h"
#include "gig/provider.h"
#include "gig/registry.h"

namespace gig {
namespace GIG_TEST_LOCAL {

struct Counted : PluginObject {
  std::string made_as;
};

// Provides "echo:<anything>" as a plugin of whatever kind is asked, except
// "echo:refused"; counts how often it is asked.
class EchoProvider : public PluginProvider {
 public:
  explicit EchoProvider(int* calls) : calls_(calls) {}
  PluginSpec Provide(const std::string& target, const std::string& kind, const std::string& path,
                     int line) const override {
    ++*calls_;
    if (target == "refused") throw ConfigError(path, "echo cannot provide 'refused'", line);
    PluginSpec spec;
    spec.kind = kind;
    spec.version = "2.0.0";
    spec.summary = "echo of " + target;
    spec.schema.Int("loud", "how loud").Default(1);
    spec.factory = [target](const CreateContext&) {
      auto made = std::make_unique<Counted>();
      made->made_as = target;
      return made;
    };
    return spec;
  }

 private:
  int* calls_;
};

Manifest ProviderManifest(int* calls, int* made) {
  Manifest m;
  m.library = "static-echo";
  PluginSpec spec;
  spec.name = "echo";
  spec.kind = kind::kProvider;
  spec.version = "1.0.0";
  spec.factory = [calls, made](const CreateContext&) {
    ++*made;
    return std::make_unique<EchoProvider>(calls);
  };
  m.plugins.push_back(spec);
  return m;
}

TEST(RegistryProviderTest, ResolvesPrefixedNamesOnceEach) {
  int calls = 0, made = 0;
  Registry registry;
  registry.AddStatic(ProviderManifest(&calls, &made), "static");
  EXPECT_EQ(registry.Find("echo:a.B"), nullptr);  // nothing asked yet: nothing made
  EXPECT_EQ(made, 0);

  const PluginSpec& spec = registry.Require("echo:a.B", kind::kFollower, "x.plugin", 3);
  EXPECT_EQ(spec.name, "echo:a.B");
  EXPECT_EQ(spec.kind, kind::kFollower);
  EXPECT_EQ(spec.interface_version, interface_version::kFollower);
  EXPECT_NE(spec.schema.Find("loud"), nullptr);
  EXPECT_EQ(&registry.Require("echo:a.B", kind::kFollower, "x.plugin"), &spec);
  registry.Require("echo:c", kind::kPlayer, "y.plugin");
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(made, 1);  // one provider per registry

  const PluginInfo* info = registry.Find("echo:a.B");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->version, "2.0.0");
  EXPECT_EQ(info->summary, "echo of a.B");

  const Params params(YAML::Load("{loud: 2}"), "x", SourceInfo{});
  auto object = registry.Create<Counted>("echo:a.B", kind::kFollower, CreateContext{params, nullptr, &registry});
  EXPECT_EQ(object->made_as, "a.B");
}

TEST(RegistryProviderTest, ProviderErrorsKindsAndUnknownPrefixesAreConfigErrors) {
  int calls = 0, made = 0;
  Registry registry;
  registry.AddStatic(ProviderManifest(&calls, &made), "static");
  try {
    registry.Require("echo:refused", kind::kFollower, "game.players[0].plugin", 7);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "game.players[0].plugin");
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("cannot provide 'refused'"), std::string::npos);
  }
  registry.Require("echo:x", kind::kFollower, "a");
  EXPECT_THROW(registry.Require("echo:x", kind::kSolver, "b"), ConfigError);  // made as a follower
  try {
    registry.Require("other:x", kind::kFollower, "c");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no plugin provider 'other'"), std::string::npos) << e.what();
  }
  // Not a provided name: a prefix of a plugin that is no provider, or no target.
  EXPECT_FALSE(SplitProvidedName("echo:"));
  EXPECT_FALSE(SplitProvidedName(":x"));
  EXPECT_FALSE(SplitProvidedName("echo:a b"));
  std::string prefix, target;
  EXPECT_TRUE(SplitProvidedName("python:m.C", &prefix, &target));
  EXPECT_EQ(prefix, "python");
  EXPECT_EQ(target, "m.C");
}

}  // namespace
}  // namespace gig
