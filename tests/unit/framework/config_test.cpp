// Loading documents, command-line overrides, YAML and JSON output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "catch_config_error.h"
#include <yaml-cpp/yaml.h>

#include <boost/filesystem.hpp>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "gig/config.h"
#include "gig/error.h"
#include "gig/params.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using ::testing::StartsWith;

using gig::testing::Catch;

const char* kCase = R"(model:
  layers:
    - robots: [[0, 0], [1, 0]]
    - robots: [[0, 1], [1, 1]]
game:
  players:
    - name: leader
      max_move: 0.2
    - name: follower
      max_move: 0.3
solver:
  plugin: mosek
)";

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = boost::filesystem::temp_directory_path() /
           boost::filesystem::unique_path("gig-config-test-%%%%-%%%%");
    boost::filesystem::create_directories(dir_);
  }
  void TearDown() override { boost::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  boost::filesystem::path dir_;
};

// --- loading ----------------------------------------------------------------------

using LoadFile = TempDir;

TEST_F(LoadFile, ReadsAMap) {
  std::string path = Write("case1.yaml", kCase);
  Document doc = LoadDocumentFile(path);
  EXPECT_EQ(doc.source.file, path);
  EXPECT_TRUE(doc.root.IsMap());
  EXPECT_EQ(doc.root["solver"]["plugin"].as<std::string>(), "mosek");
  EXPECT_EQ(LineOf(doc.root["solver"]["plugin"]), 12);
}

TEST_F(LoadFile, MissingFile) {
  std::string path = (dir_ / "nope.yaml").string();
  ConfigError err = Catch([&] { LoadDocumentFile(path); });
  EXPECT_EQ(err.path(), "");
  EXPECT_EQ(err.line(), -1);
  EXPECT_EQ(err.file(), path);
  EXPECT_EQ(err.message(), "cannot read config file: No such file or directory");
}

TEST_F(LoadFile, DirectoryIsNotAFile) {
  ConfigError err = Catch([&] { LoadDocumentFile(dir_.string()); });
  EXPECT_THAT(err.message(), StartsWith("cannot read config file: "));
  EXPECT_EQ(err.file(), dir_.string());
}

TEST_F(LoadFile, InvalidYamlNamesTheLine) {
  std::string text = std::string(kCase) + "extra:\n  a: 1\n b: 2\n";  // lines 13-15
  std::string path = Write("case1.yaml", text);
  ConfigError err = Catch([&] { LoadDocumentFile(path); });
  EXPECT_EQ(err.line(), 15);
  EXPECT_EQ(err.file(), path);
  EXPECT_EQ(err.message(), "invalid YAML: end of map not found");
  EXPECT_EQ(std::string(err.what()), path + ":15: invalid YAML: end of map not found");
}

TEST(LoadString, EmbeddedDocument) {
  Document doc = LoadDocumentString(kCase, "<embedded case1>");
  EXPECT_EQ(doc.source.file, "<embedded case1>");
  EXPECT_EQ(doc.root["game"]["players"].size(), 2u);
}

TEST(LoadString, InvalidYaml) {
  ConfigError err = Catch([] { LoadDocumentString("a: [1, 2\nb: 3\n", "<embedded case1>"); });
  EXPECT_EQ(err.line(), 2);
  EXPECT_EQ(err.file(), "<embedded case1>");
  EXPECT_THAT(err.message(), StartsWith("invalid YAML: "));
  EXPECT_THAT(std::string(err.what()), StartsWith("<embedded case1>:2: invalid YAML: "));
}

TEST(LoadString, RootMustBeAMap) {
  const std::string expected = "the document must be a map of sections (model, game, solver, ...)";
  EXPECT_EQ(Catch([] { LoadDocumentString("- a\n- b\n", "x"); }).message(), expected);
  EXPECT_EQ(Catch([] { LoadDocumentString("just words", "x"); }).message(), expected);
  EXPECT_EQ(Catch([] { LoadDocumentString("", "x"); }).message(), expected);
  EXPECT_EQ(Catch([] { LoadDocumentString("- a\n", "x"); }).file(), "x");
}

TEST(LoadString, MoreThanOneDocument) {
  ConfigError err = Catch([] { LoadDocumentString("a: 1\n---\nb: 2\n", "x"); });
  EXPECT_THAT(err.message(), HasSubstr("2 documents"));
}

// yaml-cpp 0.7's LoadAll never returns on these (found by fuzz/config_fuzzer):
// its parser reports an empty document at the stray token without consuming it.
TEST(LoadString, AStrayTokenWhereAValueShouldStartIsALocatedErrorNotAHang) {
  struct Case {
    std::string text;
    int line;
  };
  for (const Case& c : {Case{"\n,\n", 2}, Case{"# a comment\n  , word\n", 2},
                        Case{"a: 1\n---\n,\n", 3}}) {
    ConfigError err = Catch([&] { LoadDocumentString(c.text, "x"); });
    EXPECT_THAT(err.message(), HasSubstr("invalid YAML: unexpected ','")) << c.text;
    EXPECT_EQ(err.line(), c.line) << c.text;
  }
}

TEST(LoadString, ErrorsFromValidationCarryTheFile) {
  Document doc = LoadDocumentString(kCase, "<embedded case1>");
  Schema s;
  s.String("plugin", "").Required();
  s.Double("tolerance", "").Default(1e-8);
  Params p(Validate(doc.root["solver"], s, "solver", doc.source), "solver", doc.source);
  ConfigError err = p.Error("plugin", "no such solver");
  EXPECT_EQ(std::string(err.what()), "<embedded case1>:12: solver.plugin: no such solver");
}

TEST(DocumentTest, AssignmentRebindsOnly) {
  Document a = LoadDocumentString("x: 1\n", "a");
  YAML::Node held = a.root;  // someone still viewing a's tree
  a = LoadDocumentString("x: 2\n", "b");
  EXPECT_EQ(a.root["x"].as<int>(), 2);
  EXPECT_EQ(a.source.file, "b");
  EXPECT_EQ(held["x"].as<int>(), 1);
}

// --- overrides ----------------------------------------------------------------------

Document Case() { return LoadDocumentString(kCase, "case1.yaml"); }

TEST(Override, NumberInListItem) {
  Document doc = Case();
  ApplyOverride(doc, "game.players[0].max_move=0.1");
  EXPECT_DOUBLE_EQ(doc.root["game"]["players"][0]["max_move"].as<double>(), 0.1);
  EXPECT_DOUBLE_EQ(doc.root["game"]["players"][1]["max_move"].as<double>(), 0.3);
  EXPECT_EQ(LineOf(doc.root["game"]["players"][0]["max_move"]), -1);
  // Key order is kept.
  auto it = doc.root["game"]["players"][0].begin();
  EXPECT_EQ(it->first.as<std::string>(), "name");
  EXPECT_EQ((++it)->first.as<std::string>(), "max_move");
}

TEST(Override, String) {
  Document doc = Case();
  ApplyOverride(doc, "solver.plugin=csdp");
  EXPECT_EQ(doc.root["solver"]["plugin"].as<std::string>(), "csdp");
}

TEST(Override, ListValueIntoNestedList) {
  Document doc = Case();
  ApplyOverride(doc, "model.layers[1].robots[0]=[0.5, 0]");
  EXPECT_EQ(doc.root["model"]["layers"][1]["robots"][0].as<std::vector<double>>(),
            (std::vector<double>{0.5, 0}));
  EXPECT_EQ(doc.root["model"]["layers"][1]["robots"][1].as<std::vector<double>>(),
            (std::vector<double>{1, 1}));
  EXPECT_EQ(doc.root["model"]["layers"][0]["robots"][0].as<std::vector<double>>(),
            (std::vector<double>{0, 0}));
}

TEST(Override, YamlValues) {
  Document doc = Case();
  ApplyOverride(doc, "solver.verbose=true");
  ApplyOverride(doc, "solver.options={a: 1, b: [x, y]}");
  ApplyOverride(doc, "solver.start=[1,2]");
  ApplyOverride(doc, "solver.note=a=b");  // only the first '=' splits
  EXPECT_TRUE(doc.root["solver"]["verbose"].as<bool>());
  EXPECT_EQ(doc.root["solver"]["options"]["a"].as<int>(), 1);
  EXPECT_EQ(doc.root["solver"]["options"]["b"][1].as<std::string>(), "y");
  EXPECT_EQ(doc.root["solver"]["start"].as<std::vector<int>>(), (std::vector<int>{1, 2}));
  EXPECT_EQ(doc.root["solver"]["note"].as<std::string>(), "a=b");
}

TEST(Override, CreatesMissingMaps) {
  Document doc = Case();
  ApplyOverride(doc, "record.output.dir=/tmp/out");
  EXPECT_EQ(doc.root["record"]["output"]["dir"].as<std::string>(), "/tmp/out");
  Document empty = LoadDocumentString("model:\ngame: {}\n", "x");
  ApplyOverride(empty, "model.size=3");
  EXPECT_EQ(empty.root["model"]["size"].as<int>(), 3);
}

TEST(Override, EmptyValueIsNull) {
  Document doc = Case();
  ApplyOverride(doc, "solver.plugin=");
  EXPECT_TRUE(doc.root["solver"]["plugin"].IsNull());
}

TEST(Override, LaterErrorsHaveThePathAndNoLine) {
  Document doc = Case();
  ApplyOverride(doc, "game.players[1].max_move=-1");
  auto player = std::make_shared<Schema>();
  player->String("name", "").Required();
  player->Double("max_move", "").Default(0.2).Min(0.0, true);
  Schema game;
  game.ListOf("players", player, "").Required();
  ConfigError err = Catch([&] { Validate(doc.root["game"], game, "game", doc.source); });
  EXPECT_EQ(err.path(), "game.players[1].max_move");
  EXPECT_EQ(err.line(), -1);
  EXPECT_EQ(err.message(), "expected a number > 0, got -1");
}

ConfigError OverrideError(const std::string& assignment) {
  Document doc = Case();
  return Catch([&] { ApplyOverride(doc, assignment); });
}

TEST(Override, IndexOutOfRange) {
  ConfigError err = OverrideError("game.players[5].max_move=1");
  EXPECT_EQ(err.path(), "--set game.players[5].max_move=1");
  EXPECT_EQ(err.line(), -1);
  EXPECT_EQ(err.message(), "game.players[5]: index 5 out of range (the list has 2 items)");
  EXPECT_EQ(OverrideError("game.players[2]=1").message(),
            "game.players[2]: index 2 out of range (the list has 2 items)");
}

TEST(Override, IndexIntoNonList) {
  EXPECT_EQ(OverrideError("solver.plugin[0]=x").message(),
            "solver.plugin: cannot take item [0] of a scalar (not a list)");
  EXPECT_EQ(OverrideError("solver[0]=x").message(),
            "solver: cannot take item [0] of a map (not a list)");
}

TEST(Override, KeyIntoScalarOrList) {
  EXPECT_EQ(OverrideError("solver.plugin.x=1").message(),
            "solver.plugin: cannot set key 'x' in a scalar (not a map)");
  EXPECT_EQ(OverrideError("game.players.x=1").message(),
            "game.players: cannot set key 'x' in a list (not a map)");
}

TEST(Override, Malformed) {
  ConfigError no_eq = OverrideError("solver.plugin");
  EXPECT_EQ(no_eq.path(), "--set solver.plugin");
  EXPECT_THAT(no_eq.message(), HasSubstr("no '=' found"));
  EXPECT_THAT(OverrideError("=3").message(), HasSubstr("empty key path"));
  EXPECT_THAT(OverrideError(" =3").message(), HasSubstr("empty key path"));
  EXPECT_THAT(OverrideError("game..x=3").message(), HasSubstr("empty key"));
  EXPECT_THAT(OverrideError(".x=3").message(), HasSubstr("empty key"));
  EXPECT_THAT(OverrideError("game.=3").message(), HasSubstr("empty key"));
  EXPECT_THAT(OverrideError("game.players[x]=3").message(), HasSubstr("bad index '[x]'"));
  EXPECT_THAT(OverrideError("game.players[]=3").message(), HasSubstr("bad index '[]'"));
  EXPECT_THAT(OverrideError("game.players[-1]=3").message(), HasSubstr("bad index '[-1]'"));
  EXPECT_THAT(OverrideError("game.players[1=3").message(), HasSubstr("unclosed '['"));
  EXPECT_THAT(OverrideError("game.players]=3").message(), HasSubstr("unmatched ']'"));
  EXPECT_THAT(OverrideError("game.players[0]x=3").message(), HasSubstr("after ']'"));
  EXPECT_THAT(OverrideError("[0]=3").message(), HasSubstr("starts with an index"));
  EXPECT_THAT(OverrideError("solver.plugin=[1, 2").message(), HasSubstr("not valid YAML"));
}

// --- output ------------------------------------------------------------------------

TEST(EmitYaml, BlockStyleRoundTrip) {
  Document doc = Case();
  std::string text = EmitYaml(doc.root);
  EXPECT_THAT(text, StartsWith("model:\n  layers:\n"));
  EXPECT_THAT(text, HasSubstr("    - robots:\n        - [0, 0]\n        - [1, 0]\n"));
  EXPECT_THAT(text, HasSubstr("game:\n  players:\n    - name: leader\n      max_move: 0.2\n"));
  EXPECT_EQ(text.back(), '\n');
  YAML::Node again = YAML::Load(text);
  EXPECT_EQ(ToJson(again), ToJson(doc.root));
}

TEST(EmitYaml, FlowMapsBecomeBlock) {
  std::string text = EmitYaml(YAML::Load("a: {b: 1, c: [1, 2]}"));
  EXPECT_EQ(text, "a:\n  b: 1\n  c: [1, 2]\n");
}

TEST(ToJson, ScalarTypes) {
  YAML::Node node = YAML::Load(R"(int: 3
negative: -12
double: 0.5
exp: 1e-3
integral_double: 3.0
yes: true
no: False
null1: null
null2: ~
null3:
word: hello
quoted_number: "3"
quoted_bool: 'true'
version: 1.2.3
)");
  nlohmann::ordered_json j = ToJson(node);
  EXPECT_TRUE(j["int"].is_number_integer());
  EXPECT_EQ(j["int"].get<int>(), 3);
  EXPECT_EQ(j["negative"].get<int>(), -12);
  EXPECT_TRUE(j["double"].is_number_float());
  EXPECT_DOUBLE_EQ(j["double"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["exp"].get<double>(), 1e-3);
  EXPECT_TRUE(j["integral_double"].is_number_float());
  EXPECT_TRUE(j["yes"].is_boolean());
  EXPECT_TRUE(j["yes"].get<bool>());
  EXPECT_FALSE(j["no"].get<bool>());
  EXPECT_TRUE(j["null1"].is_null());
  EXPECT_TRUE(j["null2"].is_null());
  EXPECT_TRUE(j["null3"].is_null());
  EXPECT_EQ(j["word"], "hello");
  EXPECT_EQ(j["quoted_number"], "3");
  EXPECT_EQ(j["quoted_bool"], "true");
  EXPECT_EQ(j["version"], "1.2.3");
}

TEST(ToJson, KeyOrderAndNesting) {
  YAML::Node node = YAML::Load("zeta: 1\nalpha: {m: [1, {k: x}], b: 2}\nmid: []\n");
  nlohmann::ordered_json j = ToJson(node);
  EXPECT_EQ(j.dump(), R"({"zeta":1,"alpha":{"m":[1,{"k":"x"}],"b":2},"mid":[]})");
}

TEST(ToJson, NodesBuiltInCode) {
  YAML::Node node(YAML::NodeType::Map);
  node["b"] = 2.5;
  node["a"] = true;
  node["list"].push_back(1);
  EXPECT_EQ(ToJson(node).dump(), R"({"b":2.5,"a":true,"list":[1]})");
  EXPECT_TRUE(ToJson(YAML::Node()).is_null());
}

TEST(FromJson, ReadsBackAsTheSameJsonWithItsTypes) {
  const auto j = nlohmann::ordered_json::parse(R"({
    "zeta": 1, "alpha": [0.1, 2.0, -3.5e-300, 1e300, 0.30000000000000004],
    "strings": ["1", "true", "null", "~", "", "a: b", "- x", "#c", "[1]"],
    "flags": [true, false], "nothing": null, "big": 9007199254740993,
    "nested": {"b": {"c": [[1, 2], {"d": "e"}]}}, "empty": [], "none": {}
  })");
  const nlohmann::ordered_json back = ToJson(FromJson(j));
  EXPECT_EQ(back, j);
  EXPECT_EQ(back.dump(), j.dump());  // types and key order too (2.0 stays a double)
  // Through text as well, the way a generated config is saved and read.
  const Document doc = LoadDocumentString(EmitYaml(FromJson(j)), "<emitted>");
  EXPECT_EQ(ToJson(doc.root).dump(), j.dump());
}

TEST(RemoveKey, RemovesAKeyOrAListItemSoTheDefaultApplies) {
  Document doc = LoadDocumentString("a: {b: 1, c: 2}\nlist: [x, y, z]\n", "<t>");
  RemoveKey(doc, "a.b");
  RemoveKey(doc, "list[1]");
  EXPECT_EQ(ToJson(doc.root).dump(), R"({"a":{"c":2},"list":["x","z"]})");
  RemoveKey(doc, "list");
  EXPECT_FALSE(doc.root["list"].IsDefined());
}

TEST(RemoveKey, AMissingKeyOrIndexIsAnErrorNamingIt) {
  Document doc = LoadDocumentString("a: {b: 1}\nlist: [x]\n", "<t>");
  for (const char* path : {"a.nope", "nope.b", "list[3]", "a.b.c", "list.x", "a[0]", "a..b", ""}) {
    try {
      RemoveKey(doc, path);
      ADD_FAILURE() << path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), std::string("--unset ") + path) << e.what();
    }
  }
  EXPECT_EQ(ToJson(doc.root).dump(), R"({"a":{"b":1},"list":["x"]})");  // untouched
}

}  // namespace
}  // namespace gig
