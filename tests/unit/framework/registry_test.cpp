// The plugin registry against the test-only plugin libraries of
// tests/plugins (built into GIG_TEST_PLUGIN_DIR, outside the default search
// path).
#include "gig/registry.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <link.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "gig/convex_program.h"
#include "gig/params.h"
#include "gig/solver.h"
#include "registry_test_helpers.h"

namespace gig {
namespace GIG_TEST_LOCAL {

namespace fs = boost::filesystem;

const std::string kPluginDir = fs::canonical(GIG_TEST_PLUGIN_DIR).string();

std::string Lib(const std::string& name) {
  return kPluginDir + "/libgig-" + name + ".so";
}

std::vector<std::string> Names(const std::vector<PluginInfo>& infos) {
  std::vector<std::string> names;
  for (const PluginInfo& info : infos) names.push_back(info.name);
  return names;
}

PluginSpec StaticSpec(const std::string& name, const std::string& kind) {
  PluginSpec spec;
  spec.name = name;
  spec.kind = kind;
  spec.version = "1.0.0";
  spec.factory = [](const CreateContext&) {
    return std::make_unique<PluginObject>();
  };
  return spec;
}

Manifest StaticManifest(std::vector<PluginSpec> specs) {
  Manifest manifest;
  manifest.library = "static";
  manifest.plugins = std::move(specs);
  return manifest;
}

TEST(RegistryTest, GoodLibraryRegistersItsPluginsWithKindsAndSchema) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  EXPECT_TRUE(registry.problems().empty());

  const PluginInfo* echo = registry.Find("test-echo-solver");
  ASSERT_NE(echo, nullptr);
  EXPECT_EQ(echo->kind, kind::kSolver);
  EXPECT_EQ(echo->version, "1.0.0");
  EXPECT_FALSE(echo->summary.empty());
  EXPECT_EQ(echo->library_path, Lib("test-good"));
  ASSERT_NE(echo->schema, nullptr);
  ASSERT_EQ(echo->schema->specs().size(), 2u);
  EXPECT_NE(echo->schema->Find("scale"), nullptr);
  EXPECT_NE(echo->schema->Find("iterations"), nullptr);

  const PluginInfo* widget = registry.Find("test-widget");
  ASSERT_NE(widget, nullptr);
  EXPECT_EQ(widget->kind, "widget");
  EXPECT_EQ(registry.Find("test-nothing"), nullptr);
}

TEST(RegistryTest, WrongAbiLibraryIsRefusedNamingFileAndBothVersions) {
  // Hold the library ourselves so that its state survives the registry's
  // attempt, and we can check the manifest was never built.
  void* handle = dlopen(Lib("test-wrong-abi").c_str(), RTLD_LAZY | RTLD_LOCAL);
  ASSERT_NE(handle, nullptr) << dlerror();
  auto* built = static_cast<int*>(dlsym(handle, "gig_test_manifest_built"));
  ASSERT_NE(built, nullptr);

  Registry registry;
  try {
    registry.LoadLibrary(Lib("test-wrong-abi"));
    ADD_FAILURE() << "a library of another ABI was accepted";
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(Contains(what, Lib("test-wrong-abi"))) << what;
    EXPECT_TRUE(Contains(what, "ABI 999")) << what;
    EXPECT_TRUE(Contains(
        what, "this gig has ABI " + std::to_string(GIG_FRAMEWORK_ABI_VERSION)))
        << what;
    EXPECT_TRUE(Contains(what, "rebuild the plugin")) << what;
  }
  EXPECT_EQ(*built, 0) << "gig_plugin_manifest was called";
  EXPECT_EQ(registry.Find("test-wrong-abi-solver"), nullptr);
  EXPECT_TRUE(registry.List().empty());
  dlclose(handle);
}

TEST(RegistryTest, ManifestKindOtherThanTheBuiltKindIsRefusedAtLoad) {
  Registry registry;
  try {
    registry.LoadLibrary(Lib("test-kind-mismatch"));
    ADD_FAILURE() << "a library whose manifest contradicts its KIND was accepted";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()),
              Lib("test-kind-mismatch") +
                  ": plugin 'test-kind-mismatch' is a solver plugin, but the "
                  "library was built with gig_add_plugin(KIND follower): make "
                  "the KIND of its CMakeLists.txt and the kind in its manifest "
                  "agree");
  }
  EXPECT_TRUE(registry.List().empty());
}

TEST(RegistryTest, BuiltInLibrariesDeclareTheKindsTheyMakeAndMatchTheirIndexes) {
  // Every built-in library is built with KIND and has an index; loading them
  // all passes both checks, so each manifest agrees with its CMakeLists.txt
  // and with the index written at build time.
  Registry registry;
  registry.Discover({fs::canonical(std::string(GIG_BINARY_DIR) + "/lib/gig/plugins").string()});
  EXPECT_TRUE(registry.problems().empty())
      << ::testing::PrintToString(registry.problems());
  EXPECT_EQ(registry.LoadAll(), std::vector<std::string>{});
  EXPECT_GE(registry.LoadedLibraries().size(), 5u);
  EXPECT_NE(registry.Find("nash"), nullptr);
}

TEST(RegistryTest, LibraryWithoutManifestIsRefusedAsNotAPlugin) {
  Registry registry;
  try {
    registry.LoadLibrary(Lib("test-not-a-plugin"));
    ADD_FAILURE() << "a library without manifest was accepted";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()),
              Lib("test-not-a-plugin") +
                  " is not a gig plugin: it exports no gig_plugin_abi");
  }
  EXPECT_TRUE(registry.List().empty());
}

TEST(RegistryTest, UnloadableFileIsRefusedWithTheLoaderMessage) {
  TempDir dir;
  const std::string path = dir.str() + "/libgig-garbage.so";
  std::ofstream(path) << "not an ELF file\n";
  Registry registry;
  try {
    registry.LoadLibrary(path);
    ADD_FAILURE() << "a garbage file was loaded";
  } catch (const PluginError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(Contains(what, "cannot load plugin library " + path + ": "))
        << what;
    EXPECT_GT(what.size(), ("cannot load plugin library " + path + ": ").size())
        << "no loader message: " << what;
  }
}

TEST(RegistryTest, MissingFileIsRefusedNamingIt) {
  Registry registry;
  try {
    registry.LoadLibrary(kPluginDir + "/libgig-no-such-plugin.so");
    ADD_FAILURE();
  } catch (const PluginError& e) {
    EXPECT_TRUE(Contains(e.what(), "libgig-no-such-plugin.so")) << e.what();
  }
}

TEST(RegistryTest, DiscoverRecordsBadFilesAndRegistersGoodOnes) {
  Registry registry;
  registry.Discover({kPluginDir});

  for (const char* name :
       {"test-echo-solver", "test-widget", "test-throwing",
        "test-config-throwing", "test-null", "test-wrong-kind"}) {
    EXPECT_NE(registry.Find(name), nullptr) << name;
  }
  EXPECT_EQ(registry.Find("test-wrong-abi-solver"), nullptr);

  // Indexed, but refused when loaded: its manifest contradicts its KIND.
  try {
    registry.Find("test-kind-mismatch");
    ADD_FAILURE() << "a library whose manifest contradicts its KIND was loaded";
  } catch (const PluginError& e) {
    EXPECT_TRUE(Contains(e.what(), Lib("test-kind-mismatch"))) << e.what();
    EXPECT_TRUE(Contains(e.what(), "KIND follower")) << e.what();
  }

  const std::vector<std::string>& problems = registry.problems();
  ASSERT_EQ(problems.size(), 2u) << ::testing::PrintToString(problems);
  // Files are visited in name order: not-a-plugin, wrong-abi.
  EXPECT_TRUE(Contains(problems[0], Lib("test-not-a-plugin") + " has no index file " +
                                        kPluginDir + "/libgig-test-not-a-plugin.index.json: "
                                        "skipped, not loaded"))
      << problems[0];
  EXPECT_TRUE(Contains(problems[1], Lib("test-wrong-abi"))) << problems[1];
  EXPECT_TRUE(Contains(problems[1], "ABI 999")) << problems[1];
}

TEST(RegistryTest, DiscoverSkipsMissingFoldersAndFilesNotNamedLikePlugins) {
  TempDir dir;
  std::ofstream(dir.str() + "/libother.so") << "x";
  std::ofstream(dir.str() + "/libgig-notes.txt") << "x";
  fs::create_directory(dir.str() + "/libgig-folder.so");
  Registry registry;
  registry.Discover({dir.str() + "/missing", dir.str()});
  EXPECT_TRUE(registry.problems().empty())
      << ::testing::PrintToString(registry.problems());
  EXPECT_TRUE(registry.List().empty());
}

TEST(RegistryTest, LoadingTheSameLibraryTwiceRegistersItOnce) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  registry.LoadLibrary(kPluginDir + "/../plugins/libgig-test-good.so");
  registry.Discover({kPluginDir});
  for (const std::string& problem : registry.problems()) {
    EXPECT_FALSE(Contains(problem, "shadowed")) << problem;
  }
  EXPECT_NE(registry.Find("test-echo-solver"), nullptr);
}

TEST(RegistryTest, UnknownNameListsAvailablePluginsAndSuggestsTheCloseOne) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  registry.LoadLibrary(Lib("test-throwing"));
  try {
    registry.Require("test-echo-solvr", kind::kSolver, "game.solver.plugin", 12);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "game.solver.plugin");
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.message(),
              "unknown solver plugin 'test-echo-solvr'; did you mean "
              "'test-echo-solver'? available solver plugins: "
              "test-config-throwing, test-echo-solver, test-null, "
              "test-throwing");
  }
}

TEST(RegistryTest, UnknownNameFarFromEveryPluginSuggestsNothing) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  try {
    registry.Require("csdp", kind::kSolver, "solver");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.message(),
              "unknown solver plugin 'csdp'; available solver plugins: "
              "test-echo-solver; an out-of-tree plugin is found when its folder is on "
              "GIG_PLUGIN_PATH (colon-separated folders)");
  }
}

TEST(RegistryTest, KindWithoutPluginsSaysWhereItSearched) {
  TempDir dir;
  Registry registry;
  registry.Discover({kPluginDir, dir.str() + "/missing"});
  try {
    registry.Require("mas-connectivity", kind::kGame, "game.plugin");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.message(),
              "unknown game plugin 'mas-connectivity'; available game "
              "plugins: none found (searched: " +
                  kPluginDir + ", " + dir.str() +
                  "/missing); plugin files that could not be used: " +
                  registry.problems()[0] + "; " + registry.problems()[1] +
                  "; an out-of-tree plugin is found when its folder is on GIG_PLUGIN_PATH "
                  "(colon-separated folders)");
  }
}

TEST(RegistryTest, UnknownNameFromARefusedLibrarySaysWhyTheLibraryWasRefused) {
  Registry registry;
  registry.Discover({kPluginDir});
  try {
    registry.Require("test-wrong-abi-solver", kind::kSolver, "solver.plugin", 3);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_TRUE(Contains(e.message(), "unknown solver plugin 'test-wrong-abi-solver'"))
        << e.message();
    EXPECT_TRUE(Contains(e.message(), Lib("test-wrong-abi") +
                                          " was built for gig framework ABI 999"))
        << e.message();
    EXPECT_TRUE(Contains(e.message(), "rebuild the plugin against this gig")) << e.message();
  }
}

TEST(RegistryTest, PluginOfAnotherKindIsRejectedNamingBothKinds) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  try {
    registry.Require("test-widget", kind::kSolver, "solver.plugin", 4);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "solver.plugin");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.message(),
              "'test-widget' is a widget plugin, expected a solver plugin; "
              "available solver plugins: test-echo-solver");
  }
  EXPECT_EQ(registry.Require("test-widget", "widget", "x").name, "test-widget");
}

TEST(RegistryTest, CreateMakesObjectsOfTheDeclaredKindFromParams) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  Params params(YAML::Load("{plugin: test-echo-solver, scale: 2.0}"), "solver",
                SourceInfo{});
  CreateContext context{params, nullptr, &registry};
  std::shared_ptr<Solver> solver =
      registry.Create<Solver>("test-echo-solver", kind::kSolver, context);
  ASSERT_NE(solver, nullptr);
  ConvexProgram program(2);
  program.objective() << 1.0, -3.0;
  SolveResult result = AsConic(*solver).Solve(program);
  EXPECT_EQ(result.status, SolveStatus::kOptimal);
  ASSERT_EQ(result.y.size(), 2);
  EXPECT_DOUBLE_EQ(result.y[0], 2.0);
  EXPECT_DOUBLE_EQ(result.y[1], -6.0);

  auto widget = registry.Create<PluginObject>("test-widget", "widget", context);
  EXPECT_NE(widget, nullptr);
}

TEST(RegistryTest, CreatingAnUnknownNameIsAConfigErrorAtTheSection) {
  Registry registry;
  registry.LoadLibrary(Lib("test-good"));
  Params params(YAML::Load("scale: 1.0\nplugin: test-echo-solve\n"), "game.solver",
                SourceInfo{"run.yaml"});
  CreateContext context{params, nullptr, &registry};
  try {
    registry.Create<Solver>("test-echo-solve", kind::kSolver, context);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "game.solver.plugin");
    EXPECT_EQ(e.file(), "run.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(Contains(e.message(), "did you mean 'test-echo-solver'?"))
        << e.message();
  }
}

TEST(RegistryTest, ThrowingFactoryBecomesPluginErrorNamingPluginAndLibrary) {
  Registry registry;
  registry.LoadLibrary(Lib("test-throwing"));
  Params params;
  CreateContext context{params, nullptr, &registry};
  try {
    registry.Create<Solver>("test-throwing", kind::kSolver, context);
    ADD_FAILURE();
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), "plugin 'test-throwing' (" +
                                         Lib("test-throwing") +
                                         ") failed to create: boom (its factory "
                                         "threw; `gig plugins test-throwing` "
                                         "shows the parameters it takes)");
  }
}

TEST(RegistryTest, ConfigErrorFromFactoryPassesThroughUnchanged) {
  std::optional<ConfigError> caught;
  {
    Registry registry;  // gone (and the library with it) before we look
    registry.LoadLibrary(Lib("test-throwing"));
    Params params;
    CreateContext context{params, nullptr, &registry};
    try {
      registry.Create<Solver>("test-config-throwing", kind::kSolver, context);
    } catch (const ConfigError& e) {
      caught = e;
    }
  }
  ASSERT_TRUE(caught.has_value());
  EXPECT_EQ(caught->path(), "solver.tolerance");
  EXPECT_EQ(caught->message(), "must be positive");
  EXPECT_EQ(caught->line(), 7);
  EXPECT_EQ(caught->file(), "run.yaml");
}

TEST(RegistryTest, FactoryReturningNothingIsPluginError) {
  Registry registry;
  registry.LoadLibrary(Lib("test-throwing"));
  Params params;
  CreateContext context{params, nullptr, &registry};
  try {
    registry.Create<Solver>("test-null", kind::kSolver, context);
    ADD_FAILURE();
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()),
              "plugin 'test-null' (" + Lib("test-throwing") + ") returned nothing");
  }
}

TEST(RegistryTest, ObjectNotOfTheDeclaredKindIsPluginError) {
  Registry registry;
  registry.LoadLibrary(Lib("test-wrong-kind"));
  Params params;
  CreateContext context{params, nullptr, &registry};
  try {
    registry.Create<Solver>("test-wrong-kind", kind::kSolver, context);
    ADD_FAILURE();
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()),
              "plugin 'test-wrong-kind' (" + Lib("test-wrong-kind") +
                  ") declares kind 'solver' but its factory made an object "
                  "that is not a solver: fix the plugin's manifest");
  }
}

TEST(RegistryTest, LibraryStaysLoadedWhileAnObjectLivesAndUnloadsAfter) {
  const std::string file = "libgig-test-good.so";
  ASSERT_FALSE(InLinkMap(file)) << "loaded before the test";
  std::shared_ptr<Solver> solver;
  {
    Registry registry;
    registry.LoadLibrary(Lib("test-good"));
    Params params(YAML::Load("{scale: 3.0}"), "solver", SourceInfo{});
    CreateContext context{params, nullptr, &registry};
    solver = registry.Create<Solver>("test-echo-solver", kind::kSolver, context);
    ASSERT_TRUE(InLinkMap(file));
  }
  // The registry is gone; the object's code is still there.
  EXPECT_TRUE(InLinkMap(file));
  EXPECT_TRUE(InProcMaps(file));
  ConvexProgram program(1);
  program.objective() << 2.0;
  SolveResult result = AsConic(*solver).Solve(program);
  ASSERT_EQ(result.y.size(), 1);
  EXPECT_DOUBLE_EQ(result.y[0], 6.0);
  EXPECT_EQ(result.solver_message, "echo");

  solver.reset();  // the last object: the library goes with it
  EXPECT_FALSE(InLinkMap(file));
  EXPECT_FALSE(InProcMaps(file));
}

TEST(RegistryTest, GigPluginPathFoldersAppearInDefaultSearchPath) {
  TempDir a;
  TempDir b;
  ScopedEnv env("GIG_PLUGIN_PATH",
                a.str() + "::" + b.str() + ":" + a.str() + "/:" + b.str() + "/none:");
  std::vector<std::string> path = Registry::DefaultSearchPath();
  auto index = [&](const std::string& folder) {
    return std::find(path.begin(), path.end(), folder) - path.begin();
  };
  EXPECT_LT(index(a.str()), index(b.str()));
  EXPECT_LT(index(b.str()), index(b.str() + "/none"));
  EXPECT_LT(index(b.str() + "/none"), static_cast<long>(path.size()));
  EXPECT_EQ(std::count(path.begin(), path.end(), a.str()), 1) << "not deduplicated";
  EXPECT_EQ(std::count(path.begin(), path.end(), ""), 0);
  EXPECT_EQ(std::find(path.begin(), path.end(), kPluginDir), path.end())
      << "test plugins must not be on the default path";
}

TEST(RegistryTest, DefaultSearchPathHasTheInstallFolderBesideTheExecutable) {
  ScopedEnv env("GIG_PLUGIN_PATH", "");
  std::vector<std::string> path = Registry::DefaultSearchPath();
  // The test runs from <build>/bin: <build>/lib/gig/plugins, which is also
  // the build tree's folder, listed once.
  fs::path exe = fs::canonical("/proc/self/exe");
  std::string install =
      fs::weakly_canonical(exe.parent_path().parent_path() / "lib/gig/plugins")
          .string();
  EXPECT_EQ(std::count(path.begin(), path.end(), install), 1)
      << ::testing::PrintToString(path);
}

TEST(RegistryTest, ListIsSortedByKindThenNameAndFiltersByKind) {
  Registry registry;
  registry.AddStatic(StaticManifest({StaticSpec("zeta", "game"),
                                     StaticSpec("beta", kind::kSolver),
                                     StaticSpec("alpha", "game"),
                                     StaticSpec("omega", kind::kFollower)}),
                     "static:test");
  registry.LoadLibrary(Lib("test-good"));
  std::vector<PluginInfo> all = registry.List();
  EXPECT_EQ(Names(all),
            (std::vector<std::string>{"omega", "alpha", "zeta", "beta",
                                      "test-echo-solver", "test-widget"}));
  EXPECT_EQ(Names(registry.List(kind::kSolver)),
            (std::vector<std::string>{"beta", "test-echo-solver"}));
  EXPECT_TRUE(registry.List("concept").empty());
  EXPECT_EQ(registry.Find("alpha")->library_path, "static:test");
}

TEST(RegistryTest, DuplicateNameIsShadowedAndTheFirstRegisteredWins) {
  Registry registry;
  registry.AddStatic(StaticManifest({StaticSpec("test-echo-solver", "fake")}),
                     "static:first");
  registry.LoadLibrary(Lib("test-good"));
  registry.AddStatic(StaticManifest({StaticSpec("test-widget", "fake")}),
                     "static:last");

  EXPECT_EQ(registry.Find("test-echo-solver")->kind, "fake");
  EXPECT_EQ(registry.Find("test-echo-solver")->library_path, "static:first");
  EXPECT_EQ(registry.Find("test-widget")->kind, "widget");
  EXPECT_EQ(registry.problems(),
            (std::vector<std::string>{
                "plugin 'test-echo-solver' in " + Lib("test-good") +
                    " is shadowed by static:first",
                "plugin 'test-widget' in static:last is shadowed by " +
                    Lib("test-good")}));
}

TEST(RegistryTest, StaticManifestMayBeATemporaryAndCreatesObjects) {
  Registry registry;
  registry.AddStatic(StaticManifest({StaticSpec("plain", "thing")}), "static");
  Params params;
  CreateContext context{params, nullptr, &registry};
  EXPECT_NE(registry.Create<PluginObject>("plain", "thing", context), nullptr);
  EXPECT_NE(registry.Find("plain")->schema, nullptr);
}

}  // namespace
}  // namespace gig
