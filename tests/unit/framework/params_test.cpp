// Schema validation and Params: every error message, its path and its line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "catch_config_error.h"
#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <string>

#include "gig/error.h"
#include "gig/params.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

const SourceInfo kSource{"case.yaml"};

using gig::testing::Catch;

ConfigError ValidateError(const std::string& text, const Schema& schema,
                          const std::string& section, const std::string& path) {
  YAML::Node doc = YAML::Load(text);
  return Catch([&] { Validate(doc[section], schema, path, kSource); });
}

// A player as in the MAS games: the anticipated follower nests three deep.
std::shared_ptr<const Schema> GameSchema() {
  auto follower = std::make_shared<Schema>();
  follower->Int("budget", "how many robots the follower may move").Default(3).Min(1);
  follower->Double("max_move", "largest move per update, metres").Default(0.2).Min(0.0, true);
  auto anticipates = std::make_shared<Schema>();
  anticipates->Object("follower", follower, "what the leader assumes of the follower");
  auto player = std::make_shared<Schema>();
  player->String("name", "who plays").Required();
  player->Double("max_move", "largest move per update (d_γ), metres").Default(0.2).Min(0.0, true);
  player->Double("weight", "share of the objective").Default(0.5).Min(0.0).Max(1.0);
  player->Bool("greedy", "update one robot at a time").Default(false);
  player->Enum("formulation", {"paper", "linearized"}, "which program").Default("paper");
  player->NumberList("start", "initial position [x, y]").Default(std::vector<double>{0.5, 0.1});
  player->Object("anticipates", anticipates, "leader's model of the follower");
  auto game = std::make_shared<Schema>();
  game->Int("rounds", "number of rounds").Default(10).Min(1);
  game->ListOf("players", player, "the players, leader first").Required();
  return game;
}

const char* kGameDoc = R"(game:
  rounds: 4
  players:
    - name: leader
    - name: follower
      anticipates:
        follower:
          budget: two
)";

// --- wrong type -----------------------------------------------------------------

TEST(Validate, WrongTypeIntegerDeepPath) {
  ConfigError err = ValidateError(kGameDoc, *GameSchema(), "game", "game");
  EXPECT_EQ(err.path(), "game.players[1].anticipates.follower.budget");
  EXPECT_EQ(err.line(), 8);
  EXPECT_EQ(err.file(), "case.yaml");
  EXPECT_EQ(err.message(), "expected an integer ≥ 1, got \"two\"");
  EXPECT_THAT(std::string(err.what()),
              HasSubstr("case.yaml:8: game.players[1].anticipates.follower.budget: "));
}

TEST(Validate, WrongTypeNumberExclusiveMin) {
  Schema s;
  s.Double("max_move", "metres").Default(0.2).Min(0.0, true);
  ConfigError err = ValidateError("p:\n  max_move: abc\n", s, "p", "game.players[0]");
  EXPECT_EQ(err.path(), "game.players[0].max_move");
  EXPECT_EQ(err.line(), 2);
  EXPECT_EQ(err.message(), "expected a number > 0, got \"abc\"");
}

TEST(Validate, WrongTypeBool) {
  Schema s;
  s.Bool("greedy", "one robot at a time").Default(false);
  ConfigError err = ValidateError("p:\n\n  greedy: yes please\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.greedy");
  EXPECT_EQ(err.line(), 3);
  EXPECT_EQ(err.message(), "expected true or false, got \"yes please\"");
}

TEST(Validate, BoolAcceptsCoreSchemaSpellings) {
  Schema s;
  s.Bool("a", "").Required();
  for (const char* text : {"true", "True", "TRUE", "false", "False", "FALSE"}) {
    YAML::Node out = Validate(YAML::Load(std::string("a: ") + text), s, "p", kSource);
    EXPECT_EQ(Params(out, "p", kSource).GetBool("a"), text[0] == 't' || text[0] == 'T');
  }
}

TEST(Validate, WrongTypeEnumWithSuggestion) {
  Schema s;
  s.Enum("formulation", {"paper", "linearized"}, "which program").Default("paper");
  ConfigError err = ValidateError("solver:\n  formulation: papr\n", s, "solver", "solver");
  EXPECT_EQ(err.path(), "solver.formulation");
  EXPECT_EQ(err.line(), 2);
  EXPECT_EQ(err.message(), "expected one of paper, linearized, got \"papr\"; did you mean 'paper'?");
}

TEST(Validate, WrongTypeEnumWithoutSuggestion) {
  Schema s;
  s.Enum("formulation", {"paper", "linearized"}, "which program").Default("paper");
  ConfigError err = ValidateError("solver:\n  formulation: qqqqqq\n", s, "solver", "solver");
  EXPECT_EQ(err.message(), "expected one of paper, linearized, got \"qqqqqq\"");
}

TEST(Validate, WrongTypeListGotMapOrScalar) {
  Schema s;
  s.ListOfScalars("names", ParamType::kString, "names");
  ConfigError map_err = ValidateError("p:\n  names: {a: 1}\n", s, "p", "p");
  EXPECT_EQ(map_err.path(), "p.names");
  EXPECT_EQ(map_err.line(), 2);
  EXPECT_EQ(map_err.message(), "expected a list, got a map");
  ConfigError scalar_err = ValidateError("p:\n  names: bob\n", s, "p", "p");
  EXPECT_EQ(scalar_err.message(), "expected a list, got a scalar");
}

TEST(Validate, WrongTypeNumberList) {
  Schema s;
  s.NumberList("start", "[x, y]").Required();
  EXPECT_EQ(ValidateError("p:\n  start: 3\n", s, "p", "p").message(),
            "expected a list of numbers, got a scalar");
  EXPECT_EQ(ValidateError("p:\n  start: {x: 3}\n", s, "p", "p").message(),
            "expected a list of numbers, got a map");
  ConfigError item = ValidateError("p:\n  start:\n    - 1\n    - abc\n", s, "p", "p");
  EXPECT_EQ(item.path(), "p.start[1]");
  EXPECT_EQ(item.line(), 4);
  EXPECT_EQ(item.message(), "expected a number, got \"abc\"");
}

TEST(Validate, NumberListBoundsApplyToItems) {
  Schema s;
  s.NumberList("start", "[x, y]").Min(0.0).Max(1.0).Required();
  ConfigError err = ValidateError("p:\n  start: [0.5, 1.5]\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.start[1]");
  EXPECT_EQ(err.line(), 2);
  EXPECT_EQ(err.message(), "expected a number in [0, 1], got 1.5");
}

TEST(Validate, WrongTypeObject) {
  auto inner = std::make_shared<Schema>();
  inner->Int("budget", "").Default(1);
  Schema s;
  s.Object("follower", inner, "");
  ConfigError err = ValidateError("p:\n  follower:\n    - 1\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.follower");
  EXPECT_EQ(err.line(), 3);
  EXPECT_EQ(err.message(), "expected a map, got a list");
}

TEST(Validate, SectionThatIsNotAMap) {
  Schema s;
  ConfigError err = ValidateError("solver: [1, 2]\n", s, "solver", "solver");
  EXPECT_EQ(err.path(), "solver");
  EXPECT_EQ(err.line(), 1);
  EXPECT_EQ(err.message(), "expected a map, got a list");
}

TEST(Validate, WrongTypeScalarGivenContainer) {
  Schema s;
  s.Int("rounds", "").Min(1).Default(1);
  EXPECT_EQ(ValidateError("p:\n  rounds: [1]\n", s, "p", "p").message(),
            "expected an integer ≥ 1, got a list");
  EXPECT_EQ(ValidateError("p:\n  rounds: {a: 1}\n", s, "p", "p").message(),
            "expected an integer ≥ 1, got a map");
}

// --- numbers ------------------------------------------------------------------------

TEST(Validate, IntegerRejectsDecimalText) {
  Schema s;
  s.Int("rounds", "").Default(1);
  ConfigError err = ValidateError("p:\n  rounds: 3.0\n", s, "p", "p");
  EXPECT_EQ(err.message(), "expected an integer, got 3.0");
  YAML::Node ok = Validate(YAML::Load("rounds: 3"), s, "p", kSource);
  EXPECT_EQ(Params(ok, "p", kSource).GetInt("rounds"), 3);
}

TEST(Validate, IntegerOutsideIntRange) {
  Schema s;
  s.Int("rounds", "").Default(1).Min(1);
  ConfigError err = ValidateError("p:\n  rounds: 99999999999\n", s, "p", "p");
  EXPECT_THAT(err.message(), HasSubstr("expected an integer ≥ 1, got 99999999999"));
}

TEST(Validate, DoubleAcceptsIntegerText) {
  Schema s;
  s.Double("x", "").Required();
  YAML::Node out = Validate(YAML::Load("x: 3"), s, "p", kSource);
  EXPECT_DOUBLE_EQ(Params(out, "p", kSource).GetDouble("x"), 3.0);
  out = Validate(YAML::Load("x: -2.5e-1"), s, "p", kSource);
  EXPECT_DOUBLE_EQ(Params(out, "p", kSource).GetDouble("x"), -0.25);
}

TEST(Validate, StringAcceptsAnyScalar) {
  Schema s;
  s.String("name", "").Required();
  YAML::Node out = Validate(YAML::Load("name: 42"), s, "p", kSource);
  EXPECT_EQ(Params(out, "p", kSource).GetString("name"), "42");
  EXPECT_EQ(ValidateError("p:\n  name: [a]\n", s, "p", "p").message(),
            "expected a string, got a list");
}

TEST(Validate, OutOfRangeInteger) {
  Schema s;
  s.Int("budget", "").Default(1).Min(1);
  ConfigError err = ValidateError("p:\n  budget: -1\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.budget");
  EXPECT_EQ(err.line(), 2);
  EXPECT_EQ(err.message(), "expected an integer ≥ 1, got -1");
}

TEST(Validate, OutOfRangeClosedInterval) {
  Schema s;
  s.Double("weight", "").Default(0.5).Min(0.0).Max(1.0);
  ConfigError err = ValidateError("p:\n  weight: 1.5\n", s, "p", "p");
  EXPECT_EQ(err.message(), "expected a number in [0, 1], got 1.5");
  EXPECT_EQ(ValidateError("p:\n  weight: -0.0001\n", s, "p", "p").message(),
            "expected a number in [0, 1], got -0.0001");
  // The bounds themselves are in.
  EXPECT_NO_THROW(Validate(YAML::Load("weight: 0"), s, "p", kSource));
  EXPECT_NO_THROW(Validate(YAML::Load("weight: 1"), s, "p", kSource));
}

TEST(Validate, OutOfRangeExclusiveMinAndMaxOnly) {
  Schema s;
  s.Double("max_move", "").Default(0.2).Min(0.0, true);
  s.Double("eps", "").Default(0.1).Min(0.0, true).Max(0.5);
  s.Int("cap", "").Default(1).Max(10);
  EXPECT_EQ(ValidateError("p:\n  max_move: -0.2\n", s, "p", "p").message(),
            "expected a number > 0, got -0.2");
  EXPECT_EQ(ValidateError("p:\n  max_move: 0\n", s, "p", "p").message(),
            "expected a number > 0, got 0");
  EXPECT_EQ(ValidateError("p:\n  eps: 0.75\n", s, "p", "p").message(),
            "expected a number in (0, 0.5], got 0.75");
  EXPECT_EQ(ValidateError("p:\n  cap: 11\n", s, "p", "p").message(),
            "expected an integer ≤ 10, got 11");
}

TEST(Validate, NumbersPrintedAsWritten) {
  Schema s;
  s.Double("x", "").Default(0.1).Max(1.0);
  EXPECT_EQ(ValidateError("p:\n  x: 2.50\n", s, "p", "p").message(),
            "expected a number ≤ 1, got 2.50");
  EXPECT_EQ(ValidateError("p:\n  x: 1e3\n", s, "p", "p").message(),
            "expected a number ≤ 1, got 1e3");
}

// --- unknown and missing keys -----------------------------------------------------

TEST(Validate, UnknownKeyDidYouMean) {
  ConfigError err = ValidateError(R"(game:
  players:
    - name: leader
      max_mvoe: 0.1
)",
                                  *GameSchema(), "game", "game");
  EXPECT_EQ(err.path(), "game.players[0].max_mvoe");
  EXPECT_EQ(err.line(), 4);
  EXPECT_EQ(err.message(), "unknown key 'max_mvoe'; did you mean 'max_move'?");
}

TEST(Validate, UnknownKeyListsKnownKeys) {
  Schema s;
  s.Int("a", "").Default(1);
  s.Int("b", "").Default(1);
  s.Int("c", "").Default(1);
  ConfigError err = ValidateError("p:\n  a: 1\n  zzzzz: 2\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.zzzzz");
  EXPECT_EQ(err.line(), 3);
  EXPECT_EQ(err.message(), "unknown key 'zzzzz'; known keys: a, b, c");
}

TEST(Validate, UnknownKeySuggestionThreshold) {
  Schema s;
  s.Int("formulation", "").Default(1);
  s.Int("tolerance", "").Default(1);
  // Distance 3 from "formulation" (limit max(2, 10 / 3) = 3): suggested.
  EXPECT_EQ(ValidateError("p:\n  formulaxyn: 1\n", s, "p", "p").message(),
            "unknown key 'formulaxyn'; did you mean 'formulation'?");
  // Short keys: at most 2 edits.
  EXPECT_EQ(ValidateError("p:\n  tol: 1\n", s, "p", "p").message(),
            "unknown key 'tol'; known keys: formulation, tolerance");
}

TEST(Validate, AllowUnknownKeysPassesThemThrough) {
  Schema s;
  s.Int("a", "").Default(1);
  s.AllowUnknownKeys();
  YAML::Node out = Validate(YAML::Load("extra: {x: [1, 2]}"), s, "p", kSource);
  EXPECT_EQ(out["extra"]["x"][1].as<int>(), 2);
  EXPECT_EQ(out["a"].as<int>(), 1);
}

TEST(Validate, DuplicateKey) {
  Schema s;
  s.Int("a", "").Default(1);
  ConfigError err = ValidateError("p:\n  a: 1\n  a: 2\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.a");
  EXPECT_EQ(err.line(), 3);
  EXPECT_EQ(err.message(), "duplicate key 'a'");
}

TEST(Validate, MissingRequiredKeyUsesEnclosingMapLine) {
  Schema s;
  s.String("plugin", "the solver plugin, e.g. csdp").Required();
  s.Double("tolerance", "").Default(1e-8);
  ConfigError err = ValidateError("model: {}\nsolver:\n  tolerance: 0.1\n", s, "solver", "solver");
  EXPECT_EQ(err.path(), "solver.plugin");
  EXPECT_EQ(err.line(), 3);
  EXPECT_EQ(err.message(), "missing required key 'plugin' (the solver plugin, e.g. csdp)");
}

TEST(Validate, MissingRequiredInListItem) {
  ConfigError err = ValidateError(R"(game:
  players:
    - name: leader
    - max_move: 0.3
)",
                                  *GameSchema(), "game", "game");
  EXPECT_EQ(err.path(), "game.players[1].name");
  EXPECT_EQ(err.line(), 4);
  EXPECT_EQ(err.message(), "missing required key 'name' (who plays)");
}

TEST(Validate, NullValueCountsAsMissing) {
  Schema s;
  s.Double("max_move", "metres").Default(0.2);
  s.String("plugin", "the solver plugin").Required();
  YAML::Node out = Validate(YAML::Load("max_move:\nplugin: csdp\n"), s, "p", kSource);
  EXPECT_DOUBLE_EQ(Params(out, "p", kSource).GetDouble("max_move"), 0.2);
  ConfigError err = ValidateError("p:\n  max_move: 1\n  plugin:\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.plugin");
  EXPECT_EQ(err.line(), 3);
  EXPECT_EQ(err.message(), "missing required key 'plugin' (the solver plugin)");
}

TEST(Validate, NullSectionCountsAsEmptyMap) {
  Schema s;
  s.Int("a", "").Default(7);
  YAML::Node doc = YAML::Load("solver:\n");
  YAML::Node out = Validate(doc["solver"], s, "solver", kSource);
  EXPECT_EQ(out["a"].as<int>(), 7);
  const YAML::Node& const_doc = doc;
  out = Validate(const_doc["absent"], s, "absent", kSource);
  EXPECT_EQ(out["a"].as<int>(), 7);
}

// --- defaults and copies ------------------------------------------------------------

TEST(Validate, FillsDefaultsDeeply) {
  YAML::Node doc = YAML::Load(R"(game:
  players:
    - name: leader
    - name: follower
      anticipates:
        follower: {budget: 5}
)");
  const std::string before = YAML::Dump(doc);
  YAML::Node out = Validate(doc["game"], *GameSchema(), "game", kSource);
  EXPECT_EQ(YAML::Dump(doc), before) << "the input must not change";
  EXPECT_FALSE(doc["game"]["rounds"].IsDefined());

  EXPECT_EQ(out["rounds"].as<int>(), 10);
  ASSERT_EQ(out["players"].size(), 2u);
  YAML::Node leader = out["players"][0];
  EXPECT_EQ(leader["max_move"].as<double>(), 0.2);
  EXPECT_EQ(leader["max_move"].Scalar(), "0.2");  // shortest text, not 0.20000000000000001
  EXPECT_EQ(leader["weight"].as<double>(), 0.5);
  EXPECT_EQ(leader["greedy"].as<bool>(), false);
  EXPECT_EQ(leader["formulation"].as<std::string>(), "paper");
  EXPECT_EQ(leader["start"].as<std::vector<double>>(), (std::vector<double>{0.5, 0.1}));
  // An optional object whose keys all have defaults is created with them.
  EXPECT_EQ(leader["anticipates"]["follower"]["budget"].as<int>(), 3);
  EXPECT_EQ(leader["anticipates"]["follower"]["max_move"].as<double>(), 0.2);
  YAML::Node follower = out["players"][1];
  EXPECT_EQ(follower["anticipates"]["follower"]["budget"].as<int>(), 5);
  EXPECT_EQ(follower["anticipates"]["follower"]["max_move"].as<double>(), 0.2);
}

TEST(Validate, ResultIsADeepCopy) {
  Schema s;
  s.Int("a", "").Default(1);
  s.Any("blob", "");
  YAML::Node doc = YAML::Load("a: 2\nblob: {x: 1}\n");
  YAML::Node out = Validate(doc, s, "p", kSource);
  out["a"] = 99;
  out["blob"]["x"] = 42;
  EXPECT_EQ(doc["a"].as<int>(), 2);
  EXPECT_EQ(doc["blob"]["x"].as<int>(), 1);
}

TEST(Validate, ResultKeepsLines) {
  YAML::Node doc = YAML::Load(kGameDoc);
  doc["game"]["players"][1]["anticipates"]["follower"]["budget"] = 2;
  YAML::Node out = Validate(doc["game"], *GameSchema(), "game", kSource);
  EXPECT_EQ(LineOf(out["rounds"]), 2);
  EXPECT_EQ(LineOf(out["players"][1]["name"]), 5);
  Params follower = Params(out, "game", kSource).Children("players")[1].Child("anticipates").Child("follower");
  EXPECT_EQ(follower.path(), "game.players[1].anticipates.follower");
  ConfigError err = follower.Error("max_move", "too far for budget 2");
  EXPECT_EQ(err.path(), "game.players[1].anticipates.follower.max_move");
  // The default has no line of its own.
  EXPECT_EQ(err.line(), -1);
}

TEST(Validate, DefaultObjectIsValidatedToo) {
  auto inner = std::make_shared<Schema>();
  inner->Int("a", "").Default(1);
  inner->Int("b", "").Default(2);
  Schema s;
  YAML::Node def = YAML::Load("{a: 5}");
  s.Object("o", inner, "").DefaultNode(def);
  YAML::Node out = Validate(YAML::Node(), s, "p", kSource);
  EXPECT_EQ(out["o"]["a"].as<int>(), 5);
  EXPECT_EQ(out["o"]["b"].as<int>(), 2);
}

TEST(Validate, OptionalObjectWithRequiredKeysStaysAbsent) {
  auto inner = std::make_shared<Schema>();
  inner->Int("a", "").Required();
  Schema s;
  s.Object("o", inner, "");
  s.ListOf("items", inner, "");
  YAML::Node out = Validate(YAML::Load("{}"), s, "p", kSource);
  Params p(out, "p", kSource);
  EXPECT_FALSE(p.Has("o"));
  EXPECT_FALSE(p.Has("items"));
  EXPECT_TRUE(p.Children("items").empty());
}

TEST(Validate, NestedListsOfObjects) {
  auto robot = std::make_shared<Schema>();
  robot->NumberList("at", "position").Required();
  robot->Double("speed", "").Default(1.0).Min(0.0);
  auto layer = std::make_shared<Schema>();
  layer->Double("min_distance", "metres between robots").Default(0.1).Min(0.0, true);
  layer->ListOf("robots", robot, "");
  Schema model;
  model.ListOf("layers", layer, "").Required();
  const char* text = R"(model:
  layers:
    - robots:
        - at: [0, 0]
    - min_distance: -1
      robots:
        - at: [1, 1]
)";
  ConfigError err = ValidateError(text, model, "model", "model");
  EXPECT_EQ(err.path(), "model.layers[1].min_distance");
  EXPECT_EQ(err.line(), 5);
  EXPECT_EQ(err.message(), "expected a number > 0, got -1");

  const char* text2 = R"(model:
  layers:
    - robots:
        - at: [0, 0]
    - robots:
        - at: [1, 1]
        - at: [2, 2]
          speed: fast
)";
  ConfigError err2 = ValidateError(text2, model, "model", "model");
  EXPECT_EQ(err2.path(), "model.layers[1].robots[1].speed");
  EXPECT_EQ(err2.line(), 8);
  EXPECT_EQ(err2.message(), "expected a number ≥ 0, got \"fast\"");

  YAML::Node ok = YAML::Load(text2);
  ok["model"]["layers"][1]["robots"][1]["speed"] = 2;
  YAML::Node out = Validate(ok["model"], model, "model", kSource);
  EXPECT_EQ(out["layers"][0]["min_distance"].as<double>(), 0.1);
  EXPECT_EQ(out["layers"][1]["robots"][0]["speed"].as<double>(), 1.0);
  std::vector<Params> layers = Params(out, "model", kSource).Children("layers");
  ASSERT_EQ(layers.size(), 2u);
  std::vector<Params> robots = layers[1].Children("robots");
  ASSERT_EQ(robots.size(), 2u);
  EXPECT_EQ(robots[1].path(), "model.layers[1].robots[1]");
  EXPECT_EQ(robots[1].GetNumberList("at"), (std::vector<double>{2, 2}));
}

TEST(Validate, ListOfScalarsChecksItems) {
  Schema s;
  s.ListOfScalars("counts", ParamType::kInt, "").Min(0);
  ConfigError err = ValidateError("p:\n  counts: [1, 2, -3]\n", s, "p", "p");
  EXPECT_EQ(err.path(), "p.counts[2]");
  EXPECT_EQ(err.message(), "expected an integer ≥ 0, got -3");
  Schema e;
  e.ListOfScalars("modes", ParamType::kEnum, "");
  EXPECT_NO_THROW(Validate(YAML::Load("modes: []"), e, "p", kSource));
}

// --- schema building -------------------------------------------------------------------

TEST(Schema, BuilderAndFind) {
  Schema s;
  s.Int("a", "doc a").Default(1);
  s.Int("b", "doc b").Default(2).Required();
  ASSERT_NE(s.Find("a"), nullptr);
  EXPECT_EQ(s.Find("a")->doc, "doc a");
  EXPECT_TRUE(s.Find("b")->required);
  EXPECT_FALSE(s.Find("b")->default_value.has_value());
  EXPECT_EQ(s.Find("c"), nullptr);
  EXPECT_STREQ(ToString(ParamType::kNumberList), "number list");
}

TEST(Schema, MergeAddsAndReplaces) {
  Schema slot;
  slot.String("plugin", "which plugin").Required();
  slot.Int("x", "slot x").Default(1);
  Schema plugin;
  plugin.Int("x", "plugin x").Default(2);
  plugin.Double("tolerance", "").Default(0.5);
  slot.Merge(plugin);
  ASSERT_EQ(slot.specs().size(), 3u);
  EXPECT_EQ(slot.Find("x")->doc, "plugin x");
  EXPECT_EQ(slot.specs()[2].key, "tolerance");
}

// --- helpers --------------------------------------------------------------------------

TEST(EditDistance, Cases) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("same", "same"), 0);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("max_mvoe", "max_move"), 2);
  EXPECT_EQ(EditDistance("flaw", "lawn"), 2);
  EXPECT_EQ(EditDistance("papr", "paper"), 1);
}

TEST(JoinPath, Cases) {
  EXPECT_EQ(JoinPath("a.b", "c"), "a.b.c");
  EXPECT_EQ(JoinPath("", "c"), "c");
  EXPECT_EQ(JoinPath("a", ""), "a");
  EXPECT_EQ(JoinPath("a", 2), "a[2]");
  EXPECT_EQ(JoinPath(JoinPath("game.players", 1), "max_move"), "game.players[1].max_move");
  EXPECT_EQ(JoinPath("model", "layers[1]"), "model.layers[1]");
  EXPECT_EQ(JoinPath("model.layers", "[1].x"), "model.layers[1].x");
}

TEST(LineOf, Cases) {
  YAML::Node doc = YAML::Load("a: 1\nb:\n  c: 2\n");
  EXPECT_EQ(LineOf(doc["a"]), 1);
  EXPECT_EQ(LineOf(doc["b"]["c"]), 3);
  EXPECT_EQ(LineOf(YAML::Node(5)), -1);
  EXPECT_EQ(LineOf(YAML::Node()), -1);
  const YAML::Node& const_doc = doc;
  EXPECT_EQ(LineOf(const_doc["missing"]), -1);
}

// --- Params ---------------------------------------------------------------------------

const char* kParamsDoc = R"(solver:
  plugin: csdp
  tolerance: 1e-6
  iterations: 40
  verbose: true
  start: [1, 2.5]
  nested:
    depth: 3
  items:
    - {k: 1}
    - {k: 2}
  word: hello
)";

Params SolverParams(const YAML::Node& doc) { return Params(doc["solver"], "solver", kSource); }

TEST(Params, TypedGetters) {
  YAML::Node doc = YAML::Load(kParamsDoc);
  Params p = SolverParams(doc);
  EXPECT_EQ(p.GetString("plugin"), "csdp");
  EXPECT_DOUBLE_EQ(p.GetDouble("tolerance"), 1e-6);
  EXPECT_EQ(p.GetInt("iterations"), 40);
  EXPECT_DOUBLE_EQ(p.GetDouble("iterations"), 40.0);
  EXPECT_TRUE(p.GetBool("verbose"));
  EXPECT_EQ(p.GetNumberList("start"), (std::vector<double>{1, 2.5}));
  EXPECT_TRUE(p.Has("plugin"));
  EXPECT_FALSE(p.Has("absent"));
  Params nested = p.Child("nested");
  EXPECT_EQ(nested.path(), "solver.nested");
  EXPECT_EQ(nested.GetInt("depth"), 3);
  std::vector<Params> items = p.Children("items");
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1].path(), "solver.items[1]");
  EXPECT_EQ(items[1].GetInt("k"), 2);
  EXPECT_EQ(p.Raw("nested")["depth"].as<int>(), 3);
  EXPECT_FALSE(p.Raw("absent").IsDefined());
  EXPECT_EQ(p.source().file, "case.yaml");
}

TEST(Params, MissingKeyThrowsWithSectionLine) {
  YAML::Node doc = YAML::Load(kParamsDoc);
  Params p = SolverParams(doc);
  ConfigError err = Catch([&] { p.GetInt("absent"); });
  EXPECT_EQ(err.path(), "solver.absent");
  EXPECT_EQ(err.line(), 2);
  EXPECT_THAT(err.message(), HasSubstr("missing key 'absent'"));
  EXPECT_THROW(p.Child("absent"), ConfigError);
}

TEST(Params, NotConvertibleThrowsWithValueLine) {
  YAML::Node doc = YAML::Load(kParamsDoc);
  Params p = SolverParams(doc);
  ConfigError err = Catch([&] { p.GetInt("word"); });
  EXPECT_EQ(err.path(), "solver.word");
  EXPECT_EQ(err.line(), 12);
  EXPECT_EQ(err.message(), "expected an integer, got \"hello\"");
  EXPECT_EQ(Catch([&] { p.GetInt("tolerance"); }).message(), "expected an integer, got 1e-6");
  EXPECT_EQ(Catch([&] { p.GetBool("word"); }).message(), "expected true or false, got \"hello\"");
  EXPECT_EQ(Catch([&] { p.GetDouble("word"); }).message(), "expected a number, got \"hello\"");
  EXPECT_EQ(Catch([&] { p.GetString("nested"); }).message(), "expected a string, got a map");
  EXPECT_EQ(Catch([&] { p.GetNumberList("word"); }).message(),
            "expected a list of numbers, got a scalar");
  EXPECT_EQ(Catch([&] { p.Child("word"); }).message(), "expected a map, got a scalar");
  EXPECT_EQ(Catch([&] { p.Children("word"); }).message(), "expected a list, got a scalar");
}

TEST(Params, ErrorAndErrorAt) {
  YAML::Node doc = YAML::Load(kParamsDoc);
  Params p = SolverParams(doc);
  ConfigError err = p.Error("iterations", "too many for this solver");
  EXPECT_EQ(err.path(), "solver.iterations");
  EXPECT_EQ(err.line(), 4);
  EXPECT_EQ(err.file(), "case.yaml");
  EXPECT_EQ(err.message(), "too many for this solver");
  EXPECT_EQ(std::string(err.what()), "case.yaml:4: solver.iterations: too many for this solver");
  ConfigError absent = p.Error("warm_start", "needs a start point");
  EXPECT_EQ(absent.path(), "solver.warm_start");
  EXPECT_EQ(absent.line(), 2);
  YAML::Node item = p.Raw("items")[1]["k"];
  ConfigError at = p.ErrorAt("items[1].k", item, "k must be odd");
  EXPECT_EQ(at.path(), "solver.items[1].k");
  EXPECT_EQ(at.line(), 11);
}

TEST(Params, AssignmentDoesNotRewriteTheDocument) {
  YAML::Node doc = YAML::Load("a: {x: 1}\nb: {x: 2}\n");
  Params pa(doc["a"], "a", kSource);
  Params pb(doc["b"], "b", kSource);
  Params view = pa;
  view = pb;
  EXPECT_EQ(view.GetInt("x"), 2);
  EXPECT_EQ(doc["a"]["x"].as<int>(), 1);
  view = Params(doc["a"], "a", kSource);
  EXPECT_EQ(view.GetInt("x"), 1);
  EXPECT_EQ(doc["b"]["x"].as<int>(), 2);
  std::vector<Params> many{pa, pb, pa};
  many.erase(many.begin());
  EXPECT_EQ(doc["a"]["x"].as<int>(), 1);
  EXPECT_EQ(doc["b"]["x"].as<int>(), 2);
}

}  // namespace
}  // namespace gig
