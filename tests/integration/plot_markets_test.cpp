// `gig plot` and `gig report` on a run of another game than the MAS game: a
// Stackelberg duopoly (examples/markets/stackelberg.yaml), whose model has
// firms, no robots. The figures of every game are drawn in the market's
// words (P, market price, reaction) from run.json's language; the figures
// of robots are skipped, each with a note.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "figure_checks.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;
using Json = nlohmann::json;

std::set<std::string> FilesIn(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// One run of the duopoly for every test of the suite.
class PlotOfMarketRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = TempDir("plot-market");
    run_status_ = RunGig("run " + ExamplePath("markets/stackelberg.yaml") + " -o " + dir_ + " -q");
  }
  void SetUp() override {
    ASSERT_EQ(run_status_.status, 0) << run_status_.output;
    run_ = Json::parse(ReadBinary(dir_ + "/run.json"));
    // What the checks below rely on, from the run itself.
    ASSERT_EQ(run_["value_name"], "price");
    ASSERT_EQ(run_["language"]["value_symbol"], "P");
    ASSERT_FALSE(run_["model"].contains("robots"));
  }
  static std::string dir_;
  static CommandResult run_status_;
  Json run_;
};
std::string PlotOfMarketRun::dir_;
CommandResult PlotOfMarketRun::run_status_;

TEST_F(PlotOfMarketRun, DrawsTheFiguresOfEveryGameAndSkipsThoseOfRobotsWithANote) {
  const std::string out = dir_ + "/figures";
  const CommandResult r = RunGig("plot " + dir_ + "/run.json -o " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(FilesIn(out), (std::set<std::string>{"value.svg", "value.png", "players.svg", "players.png"}));
  for (const std::string figure : {"configuration", "network", "animation"})
    EXPECT_EQ(Count(r.output, "gig plot: note: skipping figure " + figure + ": the run's model has no robots"), 1)
        << figure << "\n" << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("model.robots")));
}

TEST_F(PlotOfMarketRun, ValueFigureIsThePriceWithAndWithoutTheFollowersReaction) {
  const std::string out = dir_ + "/value";
  const CommandResult r = RunGig("plot " + dir_ + "/run.json -o " + out + " --figures value");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto elements = ByLabel(SvgElements(out + "/value.svg"));  // parses as XML
  ASSERT_TRUE(elements.count("value"));
  ASSERT_TRUE(elements.count("follower value"));
  EXPECT_EQ(elements.at("value").paths, 1);
  EXPECT_EQ(elements.at("follower value").paths, 1);
  const std::string svg = ReadBinary(out + "/value.svg");
  EXPECT_THAT(svg, HasSubstr("market price P"));               // the y axis
  EXPECT_THAT(svg, HasSubstr("P with the reaction of market-follower"));  // the legend
  EXPECT_THAT(svg, Not(HasSubstr("λ₂")));
  EXPECT_THAT(svg, Not(HasSubstr("attack")));
}

TEST_F(PlotOfMarketRun, PlayersFigureHasOnePointPerMoveOfEachFirm) {
  const std::string out = dir_ + "/players";
  const CommandResult r = RunGig("plot " + dir_ + "/run.json -o " + out + " --figures players");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto elements = ByLabel(SvgElements(out + "/players.svg"));
  for (const auto& player : run_["config"]["game"]["players"]) {
    int moves = 0;
    for (const auto& step : run_["steps"])
      for (const auto& m : step["moves"]) moves += m["player"] == player["name"] && !m.value("skipped", false);
    ASSERT_GT(moves, 0);
    const std::string label = "player " + player["name"].get<std::string>();
    ASSERT_TRUE(elements.count(label)) << label;
    EXPECT_EQ(elements.at(label).markers, moves) << label;
  }
}

TEST_F(PlotOfMarketRun, FiguresOfRobotsAloneAreNothingToDraw) {
  const std::string out = dir_ + "/robots";
  const CommandResult r = RunGig("plot " + dir_ + "/run.json -o " + out + " --figures configuration,network");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("nothing to draw: the figures asked for are of robots, and the run's model has none"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(PlotOfMarketRun, ReportShowsThePriceInTheMarketsWords) {
  const std::string page = dir_ + "/report.html";
  const CommandResult r = RunGig("report " + dir_ + "/run.json -o " + page);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Count(r.output, "gig report: note: skipping figure "), 3) << r.output;
  const std::string html = ReadBinary(page);
  EXPECT_EQ(Count(html, "<figure class=\"gig-figure\""), 2);  // value, players
  int svgs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at), ++svgs) {
    const std::size_t close = html.find("</svg>", at);
    ASSERT_NE(close, std::string::npos);
    boost::property_tree::ptree tree;
    std::istringstream in(html.substr(at, close + 6 - at));
    EXPECT_NO_THROW(boost::property_tree::read_xml(in, tree)) << "figure " << svgs;
    at = close + 6;
  }
  EXPECT_EQ(svgs, 2);
  // The closed form (the example's header, docs/markets.md): P = 7, with and
  // without the follower's reaction (the leader anticipates it exactly), to
  // the 6 digits shown.
  EXPECT_THAT(html, HasSubstr("<tr><th>final P (market price)</th><td>7</td>"));
  EXPECT_THAT(html, HasSubstr("<tr><th>final P with the reaction of market-follower</th><td>7</td>"));
  // The follower's reaction, as the run records it: its firm and quantity.
  EXPECT_THAT(html, HasSubstr("<tr><th>the reaction of market-follower at the end</th><td>{&quot;firm&quot;:&quot;" +
                              run_["summary"]["follower_action"]["firm"].get<std::string>() + "&quot;"));
  EXPECT_THAT(html, Not(HasSubstr("λ₂")));
  EXPECT_THAT(html, Not(HasSubstr("robots / layers / links")));
}

}  // namespace
}  // namespace gig::testing
