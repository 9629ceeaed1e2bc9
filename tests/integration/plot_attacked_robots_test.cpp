// `gig plot` draws the robots a follower's action removes (run.json version
// 7: follower_action {links, robots}): squared in red in the network and
// configuration figures, with a legend entry, their links drawn as the cut;
// gig report names them.
// Checked from the SVG: the marker elements, their count and the links'
// colour. A run whose follower only cuts links has none of it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "figure_checks.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using Json = nlohmann::json;

const std::string kEventsRun =
    std::string(GIG_SOURCE_DIR) + "/tests/integration/data/three_layers_events.run.json";

// The events fixture, its last step's follower also removing `robots`.
std::string RunRemoving(const std::vector<std::string>& robots, const std::string& dir) {
  Json run = Json::parse(ReadBinary(kEventsRun));
  run["format_version"] = 7;
  Json& step = run["steps"].back();
  step["follower_action"] = Json{{"links", step["follower_action"]}, {"robots", robots}};
  run["summary"]["follower_action"] = step["follower_action"];
  const std::string path = dir + "/run.json";
  std::ofstream(path) << run.dump();
  return path;
}

// The text of plot element `label` in an SVG (empty: none): from its title
// to the next element's.
std::string ElementText(const std::string& svg, const std::string& label) {
  const std::size_t at = svg.find("<title>" + label + "</title>");
  if (at == std::string::npos) return "";
  const std::size_t next = svg.find("<title>", at + 1);
  return svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

// The colour an element's line is drawn in: its <path>'s stroke, else that
// of the <g> around the path (gnuplot leaves empty groups of the previous
// colour before it).
std::string LineColour(const std::string& element) {
  const std::size_t path = element.find("<path");
  if (path == std::string::npos) return "";
  const auto stroke_in = [&](std::size_t from, std::size_t to) -> std::string {
    for (const char* key : {"stroke='", "stroke=\""}) {
      const std::size_t at = element.find(key, from);
      if (at != std::string::npos && at < to) {
        const std::size_t start = at + std::string(key).size();
        return element.substr(start, element.find_first_of("'\"", start) - start);
      }
    }
    return "";
  };
  const std::string own = stroke_in(path, element.find('>', path));
  if (!own.empty()) return own;
  const std::size_t group = element.rfind("<g ", path);
  return group == std::string::npos ? "" : stroke_in(group, element.find('>', group));
}

class PlotAttackedRobots : public ::testing::Test {
 protected:
  void Draw(const std::string& run) {
    out_ = dir_ + "/figures";
    const CommandResult r = RunGig("plot " + run + " -o " + out_ + " --figures network,configuration");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  std::string dir_ = TempDir("plot-attacked");
  std::string out_;
};

TEST_F(PlotAttackedRobots, NetworkSquaresTheRemovedRobotsAndDrawsTheirLinksAsTheCut) {
  ASSERT_NO_FATAL_FAILURE(Draw(RunRemoving({"low.1", "high.2"}, dir_)));
  const auto elements = ByLabel(SvgElements(out_ + "/network.svg"));
  ASSERT_TRUE(elements.count("attacked robots"));
  EXPECT_EQ(elements.at("attacked robots").markers, 2);
  ASSERT_TRUE(elements.count("key attacked robots"));
  const std::string svg = ReadBinary(out_ + "/network.svg");
  EXPECT_THAT(svg, HasSubstr("removed robots"));
  // Every link of a removed robot in the cut's colour (the attack red);
  // a link of neither, as before, not.
  const Json run = Json::parse(ReadBinary(kEventsRun));
  const std::string red = "rgb(214,  39,  40)";  // kAttackColour, as gnuplot writes it
  int of_removed = 0;
  for (const auto& link : run["model"]["links"]) {
    const std::string a = link["robots"][0], b = link["robots"][1];
    const std::string text = ElementText(svg, "link " + a + "-" + b);
    ASSERT_FALSE(text.empty()) << a << "-" << b;
    const bool removed = a == "low.1" || b == "low.1" || a == "high.2" || b == "high.2";
    const bool cut = a == "ugv.3" && b == "ugv.4";  // the recorded cut link
    if (removed || cut) {
      of_removed += removed;
      EXPECT_EQ(LineColour(text), red) << a << "-" << b;
    } else {
      EXPECT_NE(LineColour(text), red) << a << "-" << b;
    }
  }
  EXPECT_GT(of_removed, 0);
}

TEST_F(PlotAttackedRobots, ConfigurationMarksThemAtTheirEndPoints) {
  ASSERT_NO_FATAL_FAILURE(Draw(RunRemoving({"low.2"}, dir_)));
  const auto elements = ByLabel(SvgElements(out_ + "/configuration.svg"));
  ASSERT_TRUE(elements.count("attacked robots"));
  EXPECT_EQ(elements.at("attacked robots").markers, 1);
  EXPECT_TRUE(elements.count("key attacked robots"));
  EXPECT_THAT(ReadBinary(out_ + "/configuration.svg"), HasSubstr("removed robots"));
}

TEST_F(PlotAttackedRobots, ALinkCutHasNoneOfIt) {
  ASSERT_NO_FATAL_FAILURE(Draw(kEventsRun));
  for (const char* figure : {"/network.svg", "/configuration.svg"}) {
    const auto elements = ByLabel(SvgElements(out_ + figure));
    EXPECT_FALSE(elements.count("attacked robots")) << figure;
    EXPECT_FALSE(elements.count("key attacked robots")) << figure;
  }
}

// gig report's summary names the removed robots after the cut links.
TEST_F(PlotAttackedRobots, ReportNamesTheRemovedRobots) {
  const std::string run = RunRemoving({"low.1", "high.2"}, dir_);
  const CommandResult r = RunGig("report " + run + " -o " + dir_ + "/report.html");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(ReadBinary(dir_ + "/report.html"), HasSubstr("ugv.3–ugv.4; robots removed: low.1, high.2"));
}

// An id the model does not have is refused with its key path, as for links.
TEST_F(PlotAttackedRobots, AnUnknownRobotIsRefusedWithItsKeyPath) {
  const std::string run = RunRemoving({"low.9"}, dir_);
  const CommandResult r = RunGig("plot " + run + " -o " + dir_ + "/figures");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("follower_action.robots[0]: no robot low.9 in model.robots"));
}

}  // namespace
}  // namespace gig::testing
