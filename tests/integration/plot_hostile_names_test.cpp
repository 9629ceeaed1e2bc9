// `gig plot` and `gig report` on a run.json whose names were written to
// attack gnuplot: backquoted shell commands, system(), newlines that end a
// string or a data block (EOD), quotes, @ macros, backslashes, control
// characters, names that map to one file name. Each name is a robot, layer,
// event, event plugin, player (in the config and in the moves), compared
// follower, the value's key or a word of the run's language in the events
// fixture. The commands run by
// the names would create files named PWNED-* in the test's folder: none may
// exist afterwards, and every figure must still be drawn.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "figure_checks.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kEventsRun =
    std::string(GIG_SOURCE_DIR) +
    "/tests/integration/data/three_layers_events.run.json";

// Replaces every string equal to `from` anywhere in `j` (a robot id is used
// in the model, the steps and the events alike).
void Rename(Json &j, const std::string &from, const std::string &to) {
  if (j.is_string() && j.get<std::string>() == from)
    j = to;
  if (j.is_structured())
    for (auto &v : j)
      Rename(v, from, to);
}

std::set<std::string> FilesIn(const std::string &dir) {
  std::set<std::string> out;
  for (const auto &e : fs::directory_iterator(dir))
    out.insert(e.path().filename().string());
  return out;
}

std::set<std::string> Pwned(const std::string &dir) {
  std::set<std::string> out;
  for (const auto &e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().rfind("PWNED", 0) == 0)
      out.insert(e.path().string());
  return out;
}

class HostileNames : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = TempDir("plot-hostile");
    const std::string touch = "touch " + dir_ + "/PWNED";
    Json run = Json::parse(ReadBinary(kEventsRun));
    // Robots.
    Rename(run, "high.1", "h`" + touch + "-robot`");
    Rename(run, "low.1", "l\nEOD\n!" + touch + "-robot-eod\n");
    Rename(run, "ugv.1", "u\"q'\\x @m $lambda");
    Rename(run, "ugv.2", "u2\"\n!" + touch + "-robot-quote\n");
    // Layers.
    for (auto &layer : run["model"]["layers"]) {
      const std::string name = layer["name"];
      if (name == "high")
        layer["name"] = "H`" + touch + "-layer`";
      if (name == "low")
        layer["name"] = "L'\n!" + touch + "-layer-newline\n#";
      if (name == "ugv")
        layer["name"] = "U\nEOD\nsystem('" + touch + "-layer-eod')\n";
    }
    // Events: names (also in the steps' active_events) and plugins.
    Rename(run, "jam-cross", "s`" + touch + "-event`");
    Rename(run, "spoof-ugv4", "x/1");
    run["events"][0]["plugin"] = "p`" + touch + "-plugin`";
    Json copy = run["events"][1];
    copy["name"] = "x_1";
    run["events"].push_back(copy);
    copy["name"] = "e\"'\\@x\u0001\nset output '" + dir_ + "/PWNED-output'\n" +
                   "`" + touch + "-event2`";
    run["events"].push_back(copy);
    copy["name"] = "../.." + std::string(300, 'z');
    run["events"].push_back(copy);
    copy["name"] = "late"; // configured after the step the run ended at
    copy["start"] = 500;
    copy["end"] = nullptr;
    copy["resilience"]["steps_to_recover"] = nullptr;
    run["events"].push_back(copy);
    for (auto &step : run["steps"])
      if (!step["active_events"].empty())
        step["active_events"].push_back("y\n!" + touch + "-active\n");
    // Players and plugin instances of the config; players of the moves.
    run["config"]["game"]["players"][0]["name"] = "P`" + touch + "-player`";
    for (auto &step : run["steps"])
      for (auto &move : step["moves"])
        if (move["player"] == "P2")
          move["player"] = "Q'\n!" + touch + "-move-player\n";
    // The value's key (in every step and the summary), the language's words
    // and a compared follower.
    const std::string value = "v`" + touch + "-value`";
    run["value_name"] = value;
    run["summary"][value] = run["summary"]["lambda2"];
    run["summary"].erase("lambda2");
    for (auto &step : run["steps"]) {
      step[value] = step["lambda2"];
      step.erase("lambda2");
      step["compared"] = {{"g\nEOD\n!" + touch + "-compared\n",
                           {{"value", step["follower_value"]}, {"action", Json::array()}}}};
    }
    run["language"]["value_symbol"] = "S`" + touch + "-symbol`";
    run["language"]["value_name"] = "n'\n!" + touch + "-value-name\n";
    run["language"]["follower_action"] = "a\"\nset output '" + dir_ + "/PWNED-action'\n";
    run["config"]["game"]["players"][1]["plugin"] =
        "mas`" + touch + "-plugin-instance`";
    events_ = run["events"].size();
    std::ofstream(dir_ + "/run.json", std::ios::binary) << run.dump();
  }
  std::string dir_;
  std::size_t events_ = 0;
};

TEST_F(HostileNames, PlotRunsNoCommandAndDrawsEveryFigure) {
  const CommandResult r = RunGig("plot " + dir_ + "/run.json -o " + dir_ +
                                 "/figures --size 400x300 --gif-size 200x150");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Pwned(dir_), std::set<std::string>{});
  ASSERT_TRUE(fs::exists(dir_ + "/figures")) << r.output;
  const std::set<std::string> files = FilesIn(dir_ + "/figures");
  std::multiset<std::string>
      drawn_events; // the event drawn by each resilience figure
  for (const auto &f : files) {
    // Safe file names: no leading dot, bounded, only letters, digits, - _ and
    // the extension's dot.
    EXPECT_NE(f[0], '.') << f;
    EXPECT_LE(f.size(), 100u) << f;
    EXPECT_EQ(f.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQR"
                                  "STUVWXYZ0123456789-_."),
              std::string::npos)
        << f;
    if (f.rfind("resilience-", 0) == 0 && fs::path(f).extension() == ".svg")
      for (const auto &e : SvgElements(dir_ + "/figures/" + f))
        if (e.label.rfind("event ", 0) == 0)
          drawn_events.insert(e.label.substr(6));
  }
  // One figure per event, each drawing its own event: x/1 and x_1 (and the
  // rest) do not share a file.
  EXPECT_EQ(drawn_events.size(), events_);
  EXPECT_EQ(
      std::set<std::string>(drawn_events.begin(), drawn_events.end()).size(),
      events_);
  for (const std::string name : {std::string("x/1"), std::string("x_1"),
                                 "s`touch " + dir_ + "/PWNED-event`"})
    EXPECT_EQ(drawn_events.count(name), 1u) << name;
  for (const std::string f : {"configuration.svg", "network.svg", "value.svg",
                              "players.svg", "animation.gif"})
    EXPECT_TRUE(files.count(f)) << f;
  // The labels are the names, whatever they hold, in well-formed SVG.
  const auto network = ByLabel(SvgElements(dir_ + "/figures/network.svg"));
  ASSERT_TRUE(network.count("robots H`touch " + dir_ + "/PWNED-layer`"));
  EXPECT_EQ(network.at("robots H`touch " + dir_ + "/PWNED-layer`").markers, 2);
  const auto configuration =
      ByLabel(SvgElements(dir_ + "/figures/configuration.svg"));
  EXPECT_TRUE(
      configuration.count("trajectory h`touch " + dir_ + "/PWNED-robot`"));
  const auto value = ByLabel(SvgElements(dir_ + "/figures/value.svg"));
  EXPECT_EQ(value.count("compared g\nEOD\n!touch " + dir_ + "/PWNED-compared\n"), 1u);
  const auto players = ByLabel(SvgElements(dir_ + "/figures/players.svg"));
  EXPECT_EQ(players.count("player Q'\n!touch " + dir_ + "/PWNED-move-player\n"), 1u);
}

TEST_F(HostileNames, ReportRunsNoCommandAndShowsEveryFigure) {
  const CommandResult r = RunGig("report " + dir_ + "/run.json -o " + dir_ +
                                 "/report.html --gif-size 200x150");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Pwned(dir_), std::set<std::string>{});
  ASSERT_TRUE(fs::exists(dir_ + "/report.html")) << r.output;
  const std::string html = ReadBinary(dir_ + "/report.html");
  int figures = 0;
  for (std::size_t at = html.find("<figure class=\"gig-figure\"");
       at != std::string::npos;
       at = html.find("<figure class=\"gig-figure\"", at + 1))
    ++figures;
  EXPECT_EQ(figures, 5 + static_cast<int>(events_));
  // The names are shown as text, escaped.
  EXPECT_THAT(html, HasSubstr("<td>s`touch " + dir_ + "/PWNED-event`</td>"));
  EXPECT_THAT(html, HasSubstr("P`touch " + dir_ + "/PWNED-player`"));
  EXPECT_THAT(html, HasSubstr("final S`touch " + dir_ + "/PWNED-symbol`"));
  EXPECT_EQ(html.find("<td>u\"q"), std::string::npos)
      << "a quote reached the page unescaped";
  // Every inline SVG is well-formed XML, control characters and all.
  for (std::size_t at = html.find("<svg"); at != std::string::npos;
       at = html.find("<svg", at)) {
    const std::size_t close = html.find("</svg>", at);
    ASSERT_NE(close, std::string::npos);
    boost::property_tree::ptree tree;
    std::istringstream in(html.substr(at, close + 6 - at));
    EXPECT_NO_THROW(boost::property_tree::read_xml(in, tree));
    at = close + 6;
  }
}

// --unit reaches the axis labels: only plain text is accepted.
TEST(PlotUnit, CommandInTheUnitIsBadInputAndRunsNothing) {
  const std::string dir = TempDir("plot-unit");
  const CommandResult r =
      RunGig("plot " + kEventsRun + " -o " + dir +
             "/f --figures network --unit \"$(printf 'm\\n!touch " + dir +
             "/PWNED-unit\\n')x\"");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--unit"));
  EXPECT_EQ(Pwned(dir), std::set<std::string>{});
  EXPECT_FALSE(fs::exists(dir + "/f"));
}

} // namespace
} // namespace gig::testing
