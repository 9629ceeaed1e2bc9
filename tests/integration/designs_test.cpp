// `gig designs`: the secure, naive and team variants of one config. Each
// variant is checked against the run of a config written by hand (the
// paper's own naive design, a team player built key by key), and the
// measures against the variants' own run.json files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gig/designs.h"
#include "gig/engine.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return Json::parse(in);
}

const Json& Summary(const RunReport& run) { return run.result["summary"]; }

TEST(Designs, TheNaiveVariantIsThePapersNaiveDesign) {
  // case3_naive.yaml is case3.yaml with `anticipates: none` and the secure
  // design's follower under `assess`: what the naive variant must be.
  Document doc = LoadDocumentFile(ExamplePath("paper/case3.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=12");
  const DesignsReport designs = RunDesigns(BuiltRegistry(), doc, {});
  Document naive = LoadDocumentFile(ExamplePath("paper/case3_naive.yaml"));
  ApplyOverride(naive, "game.schedule.max_steps=12");
  const RunReport by_hand = RunDocument(BuiltRegistry(), naive, {});
  const Json& variant = designs.result["variants"]["naive"];
  EXPECT_DOUBLE_EQ(variant["value"].get<double>(), Summary(by_hand)["lambda2"].get<double>());
  EXPECT_DOUBLE_EQ(variant["value_under_attack"].get<double>(),
                   Summary(by_hand)["follower_value"].get<double>());
  EXPECT_EQ(variant["follower_action"], Summary(by_hand)["follower_action"]);
  EXPECT_EQ(variant["steps"], Summary(by_hand)["steps"]);
}

TEST(Designs, TheTeamVariantIsOnePlayerControllingEveryRobot) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=8");
  const DesignDocuments designs = MakeDesignDocuments(BuiltRegistry(), doc);
  ASSERT_EQ(designs.variants.size(), 3u);
  ASSERT_EQ(designs.variants[2].name, "team");
  const YAML::Node players = designs.variants[2].document.root["game"]["players"];
  ASSERT_EQ(players.size(), 1u);
  EXPECT_EQ(players[0]["controls"].size(), 2u);
  EXPECT_EQ(players[0]["controls"][0].as<std::string>(), "uav");
  EXPECT_EQ(players[0]["controls"][1].as<std::string>(), "ugv");
  EXPECT_EQ(players[0]["period"].as<int>(), 2);  // P1's, the shorter

  // The same team written by hand: P1 of case 1 controlling both layers.
  Document by_hand = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(by_hand, "game.schedule.max_steps=8");
  YAML::Node p1 = YAML::Clone(by_hand.root["game"]["players"][0]);
  p1["name"] = "team";
  p1["controls"] = YAML::Load("[uav, ugv]");
  YAML::Node team_players(YAML::NodeType::Sequence);
  team_players.push_back(p1);
  by_hand.root["game"]["players"] = team_players;
  const RunReport expected = RunDocument(BuiltRegistry(), by_hand, {});
  const RunReport got = RunDocument(BuiltRegistry(), designs.variants[2].document, {});
  EXPECT_DOUBLE_EQ(Summary(got)["lambda2"].get<double>(), Summary(expected)["lambda2"].get<double>());
  EXPECT_DOUBLE_EQ(Summary(got)["follower_value"].get<double>(),
                   Summary(expected)["follower_value"].get<double>());
  EXPECT_EQ(got.result["steps"].back()["positions"], expected.result["steps"].back()["positions"]);
}

TEST(Designs, TheMeasuresAreThoseOfTheVariantsRuns) {
  const std::string dir = TempDir("designs-measures");
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=10");
  DesignsOptions options;
  options.output_dir = dir;
  const DesignsReport report = RunDesigns(BuiltRegistry(), doc, options);
  EXPECT_TRUE(report.complete);
  const Json written = ReadJson(dir + "/designs.json");
  EXPECT_EQ(written, report.result);
  std::map<std::string, Json> summary;
  for (const char* v : {"secure", "naive", "team"}) {
    const Json run = ReadJson(dir + "/" + v + "/run.json");
    summary[v] = run["summary"];
    // Every variant is assessed by the secure design's exact follower.
    EXPECT_EQ(run["config"]["assess"]["plugin"], "jamming-exact") << v;
  }
  const Json& m = written["measures"];
  EXPECT_DOUBLE_EQ(m["price_of_anarchy"].get<double>(),
                   summary["team"]["follower_value"].get<double>() /
                       summary["secure"]["follower_value"].get<double>());
  EXPECT_DOUBLE_EQ(m["price_of_security"].get<double>(),
                   summary["naive"]["lambda2"].get<double>() - summary["secure"]["lambda2"].get<double>());
  EXPECT_DOUBLE_EQ(m["value_of_security"].get<double>(),
                   summary["secure"]["follower_value"].get<double>() -
                       summary["naive"]["follower_value"].get<double>());
  std::filesystem::remove_all(dir);
}

TEST(Designs, PlayersThatCannotBeMergedAreAnErrorNamingTheKey) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.players[1].max_move=0.1");
  try {
    MakeDesignDocuments(BuiltRegistry(), doc);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "game.players[1].max_move");
    EXPECT_NE(e.message().find("team"), std::string::npos) << e.what();
  }
}

TEST(Designs, AHeuristicAssessorIsRefused) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "assess={plugin: jamming-greedy, budget: 1}");
  try {
    MakeDesignDocuments(BuiltRegistry(), doc);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "assess");
    EXPECT_NE(e.message().find("heuristic"), std::string::npos) << e.what();
  }
}

TEST(Designs, NoFollowerToAssessByIsAnError) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.players[0].anticipates=none");
  ApplyOverride(doc, "game.players[1].anticipates=none");
  try {
    MakeDesignDocuments(BuiltRegistry(), doc);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "assess");
  }
}

TEST(Designs, AGameWithoutTeamsHasNoTeamVariantAndSaysWhy) {
  Document doc = LoadDocumentFile(ExamplePath("markets/stackelberg.yaml"));
  const DesignsReport report = RunDesigns(BuiltRegistry(), doc, {});
  EXPECT_FALSE(report.result["variants"].contains("team"));
  EXPECT_TRUE(report.result["measures"]["price_of_anarchy"].is_null());
  EXPECT_NE(report.result["measures"]["price_of_anarchy_undefined"].get<std::string>().find(
                "TeamComposition"),
            std::string::npos);
  EXPECT_TRUE(report.result["measures"]["price_of_security"].is_number());
}

TEST(DesignsCli, ABadConfigIsExit2WithTheKey) {
  const std::string dir = TempDir("designs-cli");
  const CommandResult r =
      RunGig("designs " + ExamplePath("paper/case1.yaml") +
             " --set game.players[1].max_move=0.1 -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("game.players[1].max_move"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/designs.json"));
  std::filesystem::remove_all(dir);
}

TEST(DesignsCli, PrintsTheThreeDesignsAndTheMeasures) {
  const std::string dir = TempDir("designs-cli-ok");
  const CommandResult r = RunGig("designs " + ExamplePath("paper/case1.yaml") +
                                 " --set game.schedule.max_steps=4 -o " + dir);
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* text : {"secure", "naive", "team", "price_of_anarchy", "value_of_security"})
    EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/designs.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
