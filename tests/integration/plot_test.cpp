// `gig plot` as a user runs it. The figures are checked as data: each SVG
// parses as XML and holds one path per trajectory and per link and one
// marker per robot (counted against the run's own model), the PNGs are
// complete images of the requested size, the GIF has one frame per step.
// Bad input: a clear error saying which, exit status 2, nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <set>

#include "figure_checks.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string DataPath(const std::string& name) { return std::string(GIG_SOURCE_DIR) + "/tests/integration/data/" + name; }

// The run with 3 layers, 3 players and 2 events (a fixture: see make_events_fixture.py).
const std::string kEventsRun = "three_layers_events.run.json";

Json ReadJson(const std::string& path) { return Json::parse(ReadBinary(path)); }

std::set<std::string> FilesIn(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// Each test draws the figures it checks (ctest runs every test in a process of its own).
class PlotOfEventsRun : public ::testing::Test {
 protected:
  void Draw(const std::string& figures) {
    dir_ = TempDir("plot-events") + "/figures";
    const CommandResult r = RunGig("plot " + DataPath(kEventsRun) + " -o " + dir_ + " --size 700x500 --gif-size 320x240" +
                                   (figures.empty() ? "" : " --figures " + figures));
    ASSERT_EQ(r.status, 0) << r.output;
    run_ = ReadJson(DataPath(kEventsRun));
  }
  std::string dir_;
  Json run_;
};

TEST_F(PlotOfEventsRun, WritesEveryFigureAndNothingElse) {
  ASSERT_NO_FATAL_FAILURE(Draw(""));
  std::set<std::string> expected{"configuration.svg", "configuration.png", "network.svg", "network.png",
                                 "value.svg",         "value.png",         "players.svg", "players.png",
                                 "animation.gif"};
  for (const auto& e : run_["events"]) {
    expected.insert("resilience-" + e["name"].get<std::string>() + ".svg");
    expected.insert("resilience-" + e["name"].get<std::string>() + ".png");
  }
  EXPECT_EQ(FilesIn(dir_), expected);
  // No staging folder left next to the output.
  for (const auto& e : fs::directory_iterator(fs::path(dir_).parent_path()))
    EXPECT_EQ(e.path().filename().string(), "figures");
}

TEST_F(PlotOfEventsRun, ConfigurationHasOnePathPerTrajectoryAndOneStartAndEndMarkerPerRobot) {
  ASSERT_NO_FATAL_FAILURE(Draw("configuration"));
  const auto elements = ByLabel(SvgElements(dir_ + "/configuration.svg"));
  const auto& robots = run_["model"]["robots"];
  for (const auto& id : robots) {
    const std::string label = "trajectory " + id.get<std::string>();
    ASSERT_TRUE(elements.count(label)) << label;
    EXPECT_EQ(elements.at(label).paths, 1) << label;
  }
  ASSERT_TRUE(elements.count("start markers"));
  ASSERT_TRUE(elements.count("end markers"));
  EXPECT_EQ(elements.at("start markers").markers, static_cast<int>(robots.size()));
  EXPECT_EQ(elements.at("end markers").markers, static_cast<int>(robots.size()));
}

TEST_F(PlotOfEventsRun, NetworkHasOnePathPerLinkAndOneMarkerPerRobotOfEachLayer) {
  ASSERT_NO_FATAL_FAILURE(Draw("network"));
  const auto elements = ByLabel(SvgElements(dir_ + "/network.svg"));
  for (const auto& link : run_["model"]["links"]) {
    const std::string label = "link " + link["robots"][0].get<std::string>() + "-" + link["robots"][1].get<std::string>();
    ASSERT_TRUE(elements.count(label)) << label;
    EXPECT_EQ(elements.at(label).paths, 1) << label;
  }
  for (const auto& layer : run_["model"]["layers"]) {
    const std::string label = "robots " + layer["name"].get<std::string>();
    ASSERT_TRUE(elements.count(label)) << label;
    EXPECT_EQ(elements.at(label).markers, static_cast<int>(layer["robots"].size())) << label;
  }
  // The last step has a spoofed robot: ringed once.
  const auto& spoofed = run_["steps"].back()["spoofed"];
  ASSERT_FALSE(spoofed.empty());
  ASSERT_TRUE(elements.count("spoofed robots"));
  EXPECT_EQ(elements.at("spoofed robots").markers, static_cast<int>(spoofed.size()));
}

TEST_F(PlotOfEventsRun, ValueHasBothCurvesAndOneShadedWindowPerEvent) {
  ASSERT_NO_FATAL_FAILURE(Draw("value"));
  const auto elements = ByLabel(SvgElements(dir_ + "/value.svg"));
  ASSERT_TRUE(elements.count("value"));
  ASSERT_TRUE(elements.count("follower value"));
  EXPECT_EQ(elements.at("value").paths, 1);
  EXPECT_EQ(elements.at("follower value").paths, 1);
  for (const auto& e : elements) EXPECT_NE(e.first.rfind("compared ", 0), 0u) << "no compared follower in this run";
  ASSERT_EQ(run_["events"].size(), 2u);
  for (const auto& e : run_["events"]) {
    const std::string label = "event " + e["name"].get<std::string>();
    ASSERT_TRUE(elements.count(label)) << label;
    EXPECT_EQ(elements.at(label).polygons, 1) << label;
  }
}

TEST_F(PlotOfEventsRun, EachEventHasAResilienceFigure) {
  ASSERT_NO_FATAL_FAILURE(Draw("resilience"));
  for (const auto& e : run_["events"]) {
    const auto elements = ByLabel(SvgElements(dir_ + "/resilience-" + e["name"].get<std::string>() + ".svg"));
    EXPECT_TRUE(elements.count("event " + e["name"].get<std::string>()));
    EXPECT_TRUE(elements.count("value"));
    EXPECT_TRUE(elements.count("value before"));
  }
}

TEST_F(PlotOfEventsRun, PlayersHasOneCurveOfOnePointPerMovePerPlayer) {
  ASSERT_NO_FATAL_FAILURE(Draw("players"));
  const auto elements = ByLabel(SvgElements(dir_ + "/players.svg"));
  // Counted from the run: the moves of each player that did not skip.
  std::map<std::string, int> moves;
  for (const auto& step : run_["steps"])
    for (const auto& m : step["moves"])
      if (!m.value("skipped", false)) ++moves[m["player"].get<std::string>()];
  ASSERT_EQ(moves.size(), run_["config"]["game"]["players"].size());
  for (const auto& [player, n] : moves) {
    const std::string label = "player " + player;
    ASSERT_TRUE(elements.count(label)) << label;
    EXPECT_EQ(elements.at(label).markers, n) << label;
  }
}

TEST_F(PlotOfEventsRun, PngsAreCompleteImagesOfTheRequestedSize) {
  ASSERT_NO_FATAL_FAILURE(Draw("configuration,network,value,players,resilience"));
  ASSERT_EQ(FilesIn(dir_).size(), 2 * (4 + run_["events"].size()));
  for (const auto& f : FilesIn(dir_)) {
    if (fs::path(f).extension() != ".png") continue;
    const ImageSize size = PngSize(dir_ + "/" + f);
    EXPECT_EQ(size.width, 700) << f;
    EXPECT_EQ(size.height, 500) << f;
  }
}

TEST_F(PlotOfEventsRun, AnimationHasOneFramePerStep) {
  ASSERT_NO_FATAL_FAILURE(Draw("animation"));
  const GifInfo gif = ReadGif(dir_ + "/animation.gif");
  EXPECT_EQ(gif.frames, static_cast<int>(run_["steps"].size()));
  EXPECT_EQ(gif.screen.width, 320);
  EXPECT_EQ(gif.screen.height, 240);
}

TEST(Plot, ValueDrawsEveryComparedFollowerWhenRecorded) {
  const std::string dir = TempDir("plot-greedy");
  Json run = ReadJson(DataPath(kEventsRun));
  for (auto& step : run["steps"])
    step["compared"] = {{"greedy", {{"value", step["follower_value"].get<double>() * 1.1}, {"action", Json::array()}}},
                        {"random", {{"value", step["follower_value"].get<double>() * 1.3}, {"action", Json::array()}}}};
  std::ofstream(dir + "/run.json") << run.dump();
  const CommandResult r = RunGig("plot " + dir + "/run.json -o " + dir + "/f --figures value");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto elements = ByLabel(SvgElements(dir + "/f/value.svg"));
  for (const std::string name : {"greedy", "random"}) {
    ASSERT_TRUE(elements.count("compared " + name)) << name;
    EXPECT_EQ(elements.at("compared " + name).paths, 1) << name;
  }
  // The legend names each in the run's language (a cut for the MAS game).
  const std::string svg = ReadBinary(dir + "/f/value.svg");
  EXPECT_THAT(svg, HasSubstr("λ₂ with the cut of greedy"));
  // The assessed follower by name: the config's first anticipated one.
  EXPECT_THAT(svg, HasSubstr("λ₂ with the cut of jamming-exact"));
}

// `assess` names the recorded follower over the anticipated ones, as the
// engine chooses it; with neither named, the legend keeps the neutral words.
TEST(Plot, ValueLegendNamesTheAssessedFollower) {
  const std::string dir = TempDir("plot-assessed");
  Json run = ReadJson(DataPath(kEventsRun));
  run["config"]["assess"] = {{"plugin", "jamming-greedy"}};
  std::ofstream(dir + "/assess.json") << run.dump();
  for (auto& player : run["config"]["game"]["players"]) player.erase("anticipates");
  run["config"].erase("assess");
  std::ofstream(dir + "/none.json") << run.dump();
  for (const auto& [file, legend] : {std::pair{"assess", "λ₂ with the cut of jamming-greedy"},
                                     std::pair{"none", "λ₂ with the follower’s cut"}}) {
    SCOPED_TRACE(file);
    const std::string out = dir + "/" + file;
    const CommandResult r = RunGig("plot " + dir + "/" + file + ".json -o " + out + " --figures value");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(ReadBinary(out + "/value.svg"), HasSubstr(legend));
  }
}

TEST(Plot, ValueDrawsTheFirst24ComparedFollowersAndSaysSo) {
  const std::string dir = TempDir("plot-many-compared");
  Json run = ReadJson(DataPath(kEventsRun));
  for (auto& step : run["steps"])
    for (int c = 0; c < 30; ++c)
      step["compared"]["c" + std::to_string(c)] = {{"value", 0.01 * c}, {"action", Json::array()}};
  std::ofstream(dir + "/run.json") << run.dump();
  const CommandResult r = RunGig("plot " + dir + "/run.json -o " + dir + "/f --figures value");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("gig plot: note: figure value: drawing the first 24 of 30 compared followers"));
  int drawn = 0;
  for (const auto& e : SvgElements(dir + "/f/value.svg")) drawn += e.label.rfind("compared c", 0) == 0;
  EXPECT_EQ(drawn, 24);
}

TEST(Plot, ARunOfItsStartAloneIsDrawn) {
  // A run that stopped after recording step 0 (aborted, interrupted).
  const std::string dir = TempDir("plot-one-step");
  Json run = ReadJson(DataPath(kEventsRun));
  run["steps"] = Json::array({run["steps"][0]});
  run.erase("events");
  std::ofstream(dir + "/run.json") << run.dump();
  const CommandResult r = RunGig("plot " + dir + "/run.json -o " + dir + "/f");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto value = ByLabel(SvgElements(dir + "/f/value.svg"));
  EXPECT_EQ(value.at("value").paths, 1);
  EXPECT_EQ(ReadGif(dir + "/f/animation.gif").frames, 1);
}

TEST(Plot, RealThreeLayerRunOfThreePlayersNeedsNoOptions) {
  const std::string dir = TempDir("plot-three");
  const CommandResult run = RunGig("run " + DataPath("three_layers.yaml") + " -o " + dir + " --set game.schedule.max_steps=4");
  ASSERT_EQ(run.status, 0) << run.output;
  const CommandResult plot = RunGig("plot " + dir + "/run.json");
  ASSERT_EQ(plot.status, 0) << plot.output;
  const Json result = ReadJson(dir + "/run.json");
  ASSERT_EQ(result["model"]["layers"].size(), 3u);
  // Default folder: figures/ next to run.json; no events, so no resilience figures.
  EXPECT_EQ(FilesIn(dir + "/figures"),
            (std::set<std::string>{"configuration.svg", "configuration.png", "network.svg", "network.png",
                                   "value.svg", "value.png", "players.svg", "players.png", "animation.gif"}));
  const auto config = ByLabel(SvgElements(dir + "/figures/configuration.svg"));
  EXPECT_EQ(config.at("end markers").markers, static_cast<int>(result["model"]["robots"].size()));
  EXPECT_EQ(ReadGif(dir + "/figures/animation.gif").frames, static_cast<int>(result["steps"].size()));
  const ImageSize size = PngSize(dir + "/figures/network.png");
  EXPECT_EQ(size.width, 1050);  // the default: a paper column at 300 dpi
  EXPECT_EQ(size.height, 788);
}

TEST(Plot, FiguresOptionPicksASubset) {
  const std::string dir = TempDir("plot-subset");
  ASSERT_EQ(RunGig("run -o " + dir + " --set game.schedule.max_steps=3").status, 0);
  const CommandResult r = RunGig("plot " + dir + "/run.json -o " + dir + "/f --figures value,network");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(FilesIn(dir + "/f"), (std::set<std::string>{"network.svg", "network.png", "value.svg", "value.png"}));
  // `connectivity`, the figure's name before run.json version 3, still picks it.
  const CommandResult old = RunGig("plot " + dir + "/run.json -o " + dir + "/g --figures connectivity");
  ASSERT_EQ(old.status, 0) << old.output;
  EXPECT_EQ(FilesIn(dir + "/g"), (std::set<std::string>{"value.svg", "value.png"}));
}

TEST(Plot, UnknownFigureIsBadInputAndWritesNothing) {
  const std::string dir = TempDir("plot-unknown") + "/f";
  const CommandResult r = RunGig("plot " + DataPath(kEventsRun) + " -o " + dir + " --figures network,netwrok");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("unknown figure 'netwrok'"));
  EXPECT_THAT(r.output, HasSubstr("configuration, network, value, players, animation, resilience"));
  EXPECT_FALSE(fs::exists(dir));
}

// A lowest value at rounding level (λ₂ of a network the event disconnected:
// 1.1e-16) is shown as 0, saying so; a real one keeps its digits. Both are
// in the legend, with the level before (the legend once had room for two
// entries only and dropped them).
TEST(Plot, ResilienceShowsARoundingLevelMinimumAsZero) {
  const std::string dir = TempDir("plot-zero-min");
  Json run = ReadJson(DataPath(kEventsRun));
  run["events"][0]["resilience"]["value_min"] = 1.09718e-16;
  std::ofstream(dir + "/run.json") << run.dump();
  const CommandResult r = RunGig("plot " + dir + "/run.json -o " + dir + "/f --figures resilience");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string zero = ReadBinary(dir + "/f/resilience-" + run["events"][0]["name"].get<std::string>() + ".svg");
  EXPECT_THAT(zero, HasSubstr("lowest λ₂ = 0 (below 1e-9)"));
  EXPECT_THAT(zero, Not(HasSubstr("e-16")));
  const std::string real = ReadBinary(dir + "/f/resilience-" + run["events"][1]["name"].get<std::string>() + ".svg");
  EXPECT_THAT(real, HasSubstr("lowest λ₂ = 0.32891"));
}

TEST(Plot, ResilienceOfARunWithoutEventsIsBadInput) {
  const std::string dir = TempDir("plot-noevents");
  ASSERT_EQ(RunGig("run -o " + dir + " --set game.schedule.max_steps=2").status, 0);
  const CommandResult r = RunGig("plot " + dir + "/run.json -o " + dir + "/f --figures resilience");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("nothing to draw: the run has no events"));
  EXPECT_FALSE(fs::exists(dir + "/f"));
}

TEST(Plot, WithoutGnuplotSaysWhichPackageToInstall) {
  const std::string dir = TempDir("plot-nognuplot") + "/f";
  const CommandResult r = RunGig("plot " + DataPath(kEventsRun) + " -o " + dir, "PATH=/nonexistent");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("gnuplot not found"));
  EXPECT_THAT(r.output, HasSubstr("gnuplot-nox"));
  EXPECT_FALSE(fs::exists(dir));
}

// A run.json made bad in one way; the error must say which.
struct BadRun {
  std::string name;
  std::string expected;  // part of the message
};
void PrintTo(const BadRun& c, std::ostream* os) { *os << c.name; }

// `run` (version 3) as version 2 wrote it: the keys named after the MAS game
// (the mapping of docs/config.md, "run.json versions", read backwards).
Json AsVersion2(Json run) {
  const std::string value = run["value_name"];
  auto rename = [](Json& obj, const std::string& from, const std::string& to) {
    if (!obj.contains(from)) return;
    obj[to] = obj[from];
    obj.erase(from);
  };
  run["format_version"] = 2;
  run.erase("value_name");
  run.erase("language");
  rename(run["summary"], "follower_value", value + "_attacked");
  rename(run["summary"], "follower_action", "worst_attack");
  for (auto& step : run["steps"]) {
    rename(step, "follower_value", value + "_attacked");
    rename(step, "follower_action", "worst_attack");
    rename(step, "follower_details", "attack_details");
    for (auto& m : step["moves"]) rename(m, "value", "alpha");
  }
  for (auto& e : run["events"]) {
    rename(e, "resilience_follower", "resilience_attacked");
    for (const char* key : {"resilience", "resilience_attacked"})
      if (e.contains(key)) {
        rename(e[key], "value_before", value + "_before");
        rename(e[key], "value_min", value + "_min");
      }
  }
  return run;
}

std::string WriteBadRun(const std::string& name, const std::string& dir) {
  const std::string good = ReadBinary(DataPath(kEventsRun));
  std::string text;
  if (name == "truncated") {
    text = good.substr(0, good.size() / 2);
  } else if (name == "other_version") {
    Json j = Json::parse(good);
    j["format_version"] = 8;
    j["gig_version"] = "9.0.0";
    text = j.dump();
  } else if (name == "version_2") {
    text = AsVersion2(Json::parse(good)).dump();
  } else if (name == "value_name_missing") {
    Json j = Json::parse(good);
    j.erase("value_name");
    text = j.dump();
  } else if (name == "language_not_object") {
    Json j = Json::parse(good);
    j["language"] = "λ₂";
    text = j.dump();
  } else if (name == "language_word_empty") {
    Json j = Json::parse(good);
    j["language"]["value_symbol"] = "";
    text = j.dump();
  } else if (name == "value_missing_in_step") {
    Json j = Json::parse(good);
    j["steps"][2].erase("lambda2");
    text = j.dump();
  } else if (name == "follower_value_absurd") {
    Json j = Json::parse(good);
    j["steps"][2]["follower_value"] = -1e300;
    text = j.dump();
  } else if (name == "compared_value_absurd") {
    Json j = Json::parse(good);
    j["steps"][1]["compared"] = {{"greedy", {{"value", 1e300}, {"action", Json::array()}}}};
    text = j.dump();
  } else if (name == "compared_not_object") {
    Json j = Json::parse(good);
    j["steps"][1]["compared"] = {{"greedy", 0.5}};
    text = j.dump();
  } else if (name == "move_value_not_number") {
    Json j = Json::parse(good);
    j["steps"][1]["moves"][0]["value"] = "high";
    text = j.dump();
  } else if (name == "move_without_player") {
    Json j = Json::parse(good);
    j["steps"][1]["moves"][0].erase("player");
    text = j.dump();
  } else if (name == "follower_cut_unknown_robot") {
    Json j = Json::parse(good);
    j["steps"][1]["follower_action"][0][0] = "ugv.9";
    text = j.dump();
  } else if (name == "resilience_value_absurd") {
    Json j = Json::parse(good);
    j["events"][0]["resilience"]["value_before"] = 1e300;
    text = j.dump();
  } else if (name == "not_a_result") {
    text = R"({"model": {}, "steps": []})";
  } else if (name == "not_json") {
    text = "step,lambda2\n0,0.49\n";
  } else if (name == "empty") {
    text = "";
  } else if (name == "wrong_positions") {
    Json j = Json::parse(good);
    j["steps"][3]["positions"].erase(0);
    text = j.dump();
  } else if (name == "unknown_robot_in_event") {
    Json j = Json::parse(good);
    j["events"][1]["robots"][0] = "ugv.9";
    text = j.dump();
  } else if (name == "deep_nesting") {
    // Deep enough to overflow the stack of a recursive reader or writer.
    Json j = Json::parse(good);
    j["config"]["deep"] = "HERE";
    text = j.dump();
    text.replace(text.find("\"HERE\""), 6, std::string(200000, '[') + std::string(200000, ']'));
  } else if (name == "config_not_object") {
    Json j = Json::parse(good);
    j["config"] = Json::array({1, 2});
    text = j.dump();
  } else if (name == "players_not_list") {
    Json j = Json::parse(good);
    j["config"]["game"]["players"] = "P1";
    text = j.dump();
  } else if (name == "step_number_absurd") {
    Json j = Json::parse(good);
    j["steps"][2]["step"] = 1000000000000000;  // would wrap around in an int
    text = j.dump();
  } else if (name == "number_overflow") {
    Json j = Json::parse(good);
    j["steps"][3]["positions"][1][0] = 12345.5;
    text = j.dump();
    text.replace(text.find("12345.5"), 7, "1e999");
  } else if (name == "position_absurd") {
    Json j = Json::parse(good);
    j["steps"][3]["positions"][1][0] = 1e300;
    text = j.dump();
  } else if (name == "weight_negative") {
    Json j = Json::parse(good);
    j["steps"][1]["weights"][0] = -1.0;
    text = j.dump();
  } else if (name == "event_ends_before_start") {
    Json j = Json::parse(good);
    j["events"][0]["end"] = 2;
    text = j.dump();
  } else if (name == "gig_version_not_string") {
    Json j = Json::parse(good);
    j["gig_version"] = 7;
    text = j.dump();
  } else if (name == "not_utf8") {
    Json j = Json::parse(good);
    j["events"][0]["name"] = "jamXX";
    text = j.dump();
    text.replace(text.find("jamXX") + 3, 2, "\xff\xfe");
  }
  const std::string path = dir + "/run.json";
  std::ofstream(path, std::ios::binary) << text;
  // Larger than any run.json read: a sparse file, so the test stays cheap.
  if (name == "too_big") fs::resize_file(path, (std::uintmax_t{64} << 20) + 1);
  return path;
}

class PlotBadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(PlotBadInput, SaysWhichExitsWith2AndWritesNothing) {
  const BadRun& c = GetParam();
  const std::string dir = TempDir("plot-bad-" + c.name);
  const std::string path = WriteBadRun(c.name, dir);
  for (const std::string command : {"plot", "report"}) {
    const std::string out = dir + (command == "plot" ? "/figures" : "/report.html");
    const CommandResult r = RunGig(command + " " + path + " -o " + out);
    EXPECT_EQ(r.status, 2) << command << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(path + ": " + c.expected)) << command;
    EXPECT_FALSE(fs::exists(out)) << command;
    EXPECT_EQ(FilesIn(dir), std::set<std::string>{"run.json"}) << command << ": something half-written";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Runs, PlotBadInput,
    ::testing::Values(BadRun{"truncated", "truncated: the JSON ends early"},
                      BadRun{"other_version", "a result of another gig version: written by gig 9.0.0 with "
                                              "format_version 8; this gig reads format_version 3 to 7 (re-run the "
                                              "config with this gig; see docs/config.md, \"run.json versions\")"},
                      BadRun{"version_2", "a result of another gig version: written by gig 0.1.0 with "
                                          "format_version 2; this gig reads format_version 3 to 7; version 3 renamed "
                                          "version 2's keys (lambda2_attacked, worst_attack, alpha, ...: the "
                                          "mapping is in docs/config.md, \"run.json versions\")"},
                      BadRun{"value_name_missing", "value_name: missing"},
                      BadRun{"language_not_object", "language: expected an object, got string"},
                      BadRun{"language_word_empty", "language.value_symbol: expected a non-empty string"},
                      BadRun{"value_missing_in_step", "steps[2].lambda2: missing"},
                      BadRun{"follower_value_absurd", "steps[2].follower_value: expected a finite number of magnitude"},
                      BadRun{"compared_value_absurd", "steps[1].compared.greedy.value: expected a finite number of"},
                      BadRun{"compared_not_object", "steps[1].compared.greedy: expected an object, got number"},
                      BadRun{"move_value_not_number", "steps[1].moves[0].value: expected a number, got string"},
                      BadRun{"move_without_player", "steps[1].moves[0].player: missing"},
                      BadRun{"follower_cut_unknown_robot",
                             "steps[1].follower_action[0][0]: no robot ugv.9 in model.robots"},
                      BadRun{"resilience_value_absurd",
                             "events[0].resilience.value_before: expected a finite number of magnitude"},
                      BadRun{"not_a_result", "not a gig run result: expected a JSON object with \"format\": \"gig-run\""},
                      BadRun{"not_json", "not a gig run result: not valid JSON"},
                      BadRun{"empty", "the file is empty (truncated?)"},
                      BadRun{"wrong_positions", "steps[3].positions: expected 9 positions (one per robot), got 8"},
                      BadRun{"unknown_robot_in_event", "events[1].robots[0]: no robot ugv.9 in model.robots"},
                      BadRun{"deep_nesting", "not a gig run result: nested deeper than 64 levels"},
                      BadRun{"config_not_object", "config: expected an object, got array"},
                      BadRun{"players_not_list", "config.game.players: expected a list, got string"},
                      BadRun{"step_number_absurd", "steps[2].step: expected an integer from 0 to"},
                      BadRun{"number_overflow", "not a gig run result: a number too large for a double (1e999)"},
                      BadRun{"position_absurd", "steps[3].positions[1][0]: expected a finite number of magnitude"},
                      BadRun{"weight_negative", "steps[1].weights[0]: expected a number from 0 to"},
                      BadRun{"event_ends_before_start", "events[0].end: expected the last step, at least start (4)"},
                      BadRun{"gig_version_not_string", "gig_version: expected a string, got number"},
                      BadRun{"not_utf8", "not a gig run result: not valid UTF-8 at line 1, byte"},
                      BadRun{"too_big", "larger than 64 MiB"}),
    [](const auto& info) { return info.param.name; });

TEST(Plot, BadInputLeavesEarlierFiguresAsTheyWere) {
  const std::string dir = TempDir("plot-keep");
  ASSERT_EQ(RunGig("plot " + DataPath(kEventsRun) + " -o " + dir + "/f --figures network").status, 0);
  const std::string before = ReadBinary(dir + "/f/network.svg");
  const std::string bad = WriteBadRun("truncated", dir);
  EXPECT_EQ(RunGig("plot " + bad + " -o " + dir + "/f --figures network").status, 2);
  EXPECT_EQ(ReadBinary(dir + "/f/network.svg"), before);
  EXPECT_EQ(FilesIn(dir + "/f"), (std::set<std::string>{"network.svg", "network.png"}));
}

}  // namespace
}  // namespace gig::testing
