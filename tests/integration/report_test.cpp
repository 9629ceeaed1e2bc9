// `gig report`: one self-contained HTML page, checked as text and in a real
// browser: headless Chromium (Debian package chromium) renders it, takes a
// screenshot, and the page must show every figure with no console message.
// Where Chromium is not installed or cannot start, the browser test is
// skipped, saying why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "chromium.h"
#include "figure_checks.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kEventsRun = std::string(GIG_SOURCE_DIR) + "/tests/integration/data/three_layers_events.run.json";

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = TempDir("report");
    result_ = RunGig("report " + kEventsRun + " -o " + dir_ + "/report.html");
    run_ = Json::parse(ReadBinary(kEventsRun));
  }
  void SetUp() override {
    ASSERT_EQ(result_.status, 0) << result_.output;
    html_ = ReadBinary(dir_ + "/report.html");
  }
  // Figures: configuration, network, value, players, animation, one resilience per event.
  static int ExpectedFigures() { return 5 + static_cast<int>(run_["events"].size()); }

  static std::string dir_;
  static CommandResult result_;
  static Json run_;
  std::string html_;
};
std::string Report::dir_;
CommandResult Report::result_;
Json Report::run_;

TEST_F(Report, IsOneSelfContainedFileWithEveryFigure) {
  EXPECT_EQ(Count(html_, "<figure class=\"gig-figure\""), ExpectedFigures());
  // Nothing fetched: no external script, style, image or link.
  EXPECT_FALSE(std::regex_search(html_, std::regex(R"((src|href)\s*=\s*["']?(https?:|//))"))) << "external resource";
  EXPECT_EQ(Count(html_, "<link"), 0);
  EXPECT_EQ(Count(html_, "data:image/gif;base64,"), 1);  // the animation
  // Every inline SVG is well-formed XML on its own.
  // (Found by plain search: std::regex recurses per character and would
  // overflow the stack on figures of a megabyte.)
  int svgs = 0;
  for (std::size_t at = html_.find("<svg"); at != std::string::npos; at = html_.find("<svg", at), ++svgs) {
    const std::size_t close = html_.find("</svg>", at);
    ASSERT_NE(close, std::string::npos) << "figure " << svgs << " is not closed";
    boost::property_tree::ptree tree;
    std::istringstream in(html_.substr(at, close + 6 - at));
    EXPECT_NO_THROW(boost::property_tree::read_xml(in, tree)) << "figure " << svgs;
    at = close + 6;
  }
  EXPECT_EQ(svgs, ExpectedFigures() - 1);
  // No id twice: several figures share one page.
  std::set<std::string> ids;
  const std::regex id(R"(\bid=['"]([^'"]+)['"])");
  for (std::sregex_iterator it(html_.begin(), html_.end(), id), end; it != end; ++it)
    EXPECT_TRUE(ids.insert((*it)[1].str()).second) << "duplicate id " << (*it)[1].str();
}

TEST_F(Report, HoldsTheSummaryTheEventsAndTheConfigAsRun) {
  EXPECT_THAT(html_, HasSubstr("<tr><th>steps</th><td>" + std::to_string(run_["summary"]["steps"].get<int>())));
  EXPECT_THAT(html_, HasSubstr("<tr><th>solver failures</th><td>" +
                               std::to_string(run_["summary"]["solver_failures"].get<int>()) + "</td>"));
  for (const auto& e : run_["events"]) EXPECT_THAT(html_, HasSubstr("<td>" + e["name"].get<std::string>() + "</td>"));
  // The config as run, defaults included, as JSON.
  EXPECT_THAT(html_, HasSubstr("&quot;max_steps&quot;: " +
                               std::to_string(run_["config"]["game"]["schedule"]["max_steps"].get<int>())));
  EXPECT_THAT(html_, HasSubstr("&quot;anticipation&quot;: &quot;scenarios&quot;"));
}

TEST_F(Report, SpeaksTheRunsLanguage) {
  // The MAS game's words, from run.json's language.
  ASSERT_EQ(run_["language"]["value_symbol"], "λ₂");
  EXPECT_THAT(html_, HasSubstr("<tr><th>final λ₂ (algebraic connectivity)</th>"));
  EXPECT_THAT(html_, HasSubstr("<tr><th>final λ₂ with the cut of jamming-exact</th>"));
  // The follower's cut at the end, as robot ids.
  const auto& cut = run_["summary"]["follower_action"];
  ASSERT_FALSE(cut.empty());
  EXPECT_THAT(html_, HasSubstr("<tr><th>the cut of jamming-exact at the end</th><td>" + cut[0][0].get<std::string>() + "–" +
                               cut[0][1].get<std::string>()));
  EXPECT_THAT(html_, HasSubstr("<th>λ₂ before</th><th>lowest λ₂</th>"));
  EXPECT_THAT(html_, HasSubstr("<tr><th>robots / layers / links</th><td>" +
                               std::to_string(run_["model"]["robots"].size()) + " / "));
}

TEST_F(Report, OpensInHeadlessChromiumShowingEveryFigureWithoutConsoleErrors) {
  const std::string chromium = FindChromium();
  if (chromium.empty())
    GTEST_SKIP() << "chromium not found on PATH: the browser test needs the Debian package chromium "
                    "(.ci/install-deps installs it); the report itself was checked above";
  const std::string work = TempDir("report-browser");
  // The way console messages are caught must catch one: a page that logs an error.
  const std::string control = work + "/control.html";
  std::ofstream(control) << "<!DOCTYPE html><html><body><script>console.error('control message');</script></body></html>";
  const BrowserRun c = RunChromium(chromium, "--dump-dom file://" + control, work);
  if (c.status != 0 || c.out.find("<body>") == std::string::npos)
    GTEST_SKIP() << "chromium is installed but cannot render here (exit status " << c.status << "):\n" << c.log;
  ASSERT_EQ(ConsoleMessages(c.log).size(), 1u) << "the console control page's error was not seen:\n" << c.log;

  const std::string page = "file://" + fs::absolute(dir_ + "/report.html").string();
  const BrowserRun dom = RunChromium(chromium, "--dump-dom " + page, work);
  ASSERT_EQ(dom.status, 0) << dom.log;
  EXPECT_EQ(ConsoleMessages(dom.log), std::vector<std::string>{});
  // Set by the page once loaded: figures with a rendered box / decoded image.
  const std::string shown = std::to_string(ExpectedFigures()) + "/" + std::to_string(ExpectedFigures());
  EXPECT_THAT(dom.out, HasSubstr("data-figures-shown=\"" + shown + "\"")) << "figures not shown";

  const std::string shot = work + "/report.png";
  const BrowserRun s = RunChromium(chromium, "--window-size=1280,2400 --screenshot=" + shot + " " + page, work);
  ASSERT_EQ(s.status, 0) << s.log;
  EXPECT_EQ(ConsoleMessages(s.log), std::vector<std::string>{});
  const ImageSize size = PngSize(shot);
  EXPECT_EQ(size.width, 1280);
  EXPECT_EQ(size.height, 2400);
}

}  // namespace
}  // namespace gig::testing
