// The figures of a sweep, read back from their SVGs (svg_layout.h: each
// text's box from the font file's own advance widths, independently of the
// layout code's estimate): no text runs off the canvas or overlaps another,
// no tick label is wider than its slot, a categorical axis is never joined
// by a line (while a numeric one is), the y label is in the game's words as
// its run.json states them; paired sweeps get slope charts and difference
// plots, every figure also as PDF; the report's paired table, and the
// report in headless Chromium without console messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "../integration/chromium.h"
#include "svg_layout.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Three tolerances over four random games, paired by seed.
std::string PairedSweep(const std::string& dir) {
  const std::string path = dir + "/paired.yaml";
  WriteText(path, "generator: {plugin: test-finite-generator, actions: 3, max_steps: 60}\n"
                  "seeds: {from: 1, to: 4}\n"
                  "set:\n  game.schedule.tolerance: [0.001, 0.01, 0.1]\n"
                  "metrics: [value, steps]\n"
                  "pair_by: seed\n"
                  "compare:\n  axis: game.schedule.tolerance\n  names: [tight, middle, loose]\n"
                  "  pairs: [[tight, loose], [middle, loose]]\n");
  return path;
}

struct Ticks {
  std::vector<double> centres;
  std::vector<Box> boxes;  // one per tick, over its lines
};

// The x tick texts: under the plot, but the lowest text (the x label).
Ticks XTicks(const SvgLayout& l) {
  double lowest = -1;
  for (const auto& t : l.texts) lowest = std::max(lowest, t.box.y0);
  std::map<long, Box> by_centre;
  for (const auto& t : l.texts) {
    if (t.box.y0 < l.border.y1 || t.box.y0 >= lowest - 0.01) continue;
    const long key = std::lround((t.box.x0 + t.box.x1));  // twice the centre, to 1 unit
    auto [it, fresh] = by_centre.emplace(key, t.box);
    if (!fresh)
      it->second = {std::min(it->second.x0, t.box.x0), std::min(it->second.y0, t.box.y0),
                    std::max(it->second.x1, t.box.x1), std::max(it->second.y1, t.box.y1)};
  }
  Ticks out;
  for (const auto& [key, box] : by_centre) out.centres.push_back(key / 2.0), out.boxes.push_back(box);
  return out;
}

// Every text inside the canvas, no two overlapping, each x tick text no
// wider than the distance to its neighbours' centres (its slot).
void ExpectReadableLayout(const SvgLayout& l, const std::string& name) {
  ASSERT_EQ(l.width, 400) << name;
  ASSERT_GT(l.border.width(), 100) << name;
  for (const auto& t : l.texts) {
    EXPECT_GE(t.box.x0, 0) << name << ": '" << t.text << "' runs off the left";
    EXPECT_LE(t.box.x1, l.width) << name << ": '" << t.text << "' runs off the right";
    EXPECT_GE(t.box.y0, 0) << name << ": '" << t.text << "' runs off the top";
    EXPECT_LE(t.box.y1, l.height) << name << ": '" << t.text << "' runs off the bottom";
  }
  for (std::size_t i = 0; i < l.texts.size(); ++i)
    for (std::size_t j = i + 1; j < l.texts.size(); ++j)
      EXPECT_FALSE(l.texts[i].box.Overlaps(l.texts[j].box))
          << name << ": '" << l.texts[i].text << "' overlaps '" << l.texts[j].text << "'";
  const Ticks ticks = XTicks(l);
  for (std::size_t i = 0; i < ticks.centres.size(); ++i) {
    double slot = l.border.width();
    if (i > 0) slot = std::min(slot, ticks.centres[i] - ticks.centres[i - 1]);
    if (i + 1 < ticks.centres.size()) slot = std::min(slot, ticks.centres[i + 1] - ticks.centres[i]);
    EXPECT_LE(ticks.boxes[i].width(), slot + 1e-6) << name << ": tick " << i << " is wider than its slot";
  }
}

// The widest horizontal span of any path of a plot element inside the plot.
double WidestPath(const SvgLayout& l, const std::string& label) {
  double widest = 0;
  for (const auto& e : l.elements) {
    if (e.label != label) continue;
    for (const auto& path : e.paths) {
      if (path.empty()) continue;
      bool inside = true;
      double x0 = path[0].first, x1 = x0;
      for (const auto& [x, y] : path) {
        inside &= y >= l.border.y0 - 0.5 && y <= l.border.y1 + 0.5;
        x0 = std::min(x0, x), x1 = std::max(x1, x);
      }
      if (inside) widest = std::max(widest, x1 - x0);
    }
  }
  return widest;
}

class SweepFigures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0 || !fs::exists(kFontPath)) return;
    dir_ = TempDir("sweep-figures");
    sweep_ = RunGig("sweep " + PairedSweep(dir_) + " -o " + dir_ + "/out -q", kTestPlugins);
    plot_ = RunGig("plot " + dir_ + "/out/sweep.json -o " + dir_ + "/fig");
  }
  void SetUp() override {
    if (dir_.empty()) GTEST_SKIP() << "needs gnuplot (gnuplot-nox) and DejaVu Sans (fonts-dejavu-core)";
    ASSERT_EQ(sweep_.status, 0) << sweep_.output;
    ASSERT_EQ(plot_.status, 0) << plot_.output;
  }
  SvgLayout Layout(const std::string& file) const {
    return ReadSvgLayout(ReadText(dir_ + "/fig/" + file), FontMetrics(kFontPath));
  }
  static std::string dir_;
  static CommandResult sweep_, plot_;
};
std::string SweepFigures::dir_;
CommandResult SweepFigures::sweep_, SweepFigures::plot_;

TEST_F(SweepFigures, EveryFigureIsSvgPngAndPdfWithReadableLabels) {
  std::vector<std::string> svgs;
  for (const auto& e : fs::directory_iterator(dir_ + "/fig"))
    if (e.path().extension() == ".svg") svgs.push_back(e.path().stem().string());
  std::sort(svgs.begin(), svgs.end());
  // Per metric: against the axis, per group, a slope chart per comparison, the differences.
  EXPECT_EQ(svgs, (std::vector<std::string>{"steps-differences", "steps-per-group", "steps-slope-middle-vs-loose",
                                            "steps-slope-tight-vs-loose", "steps-vs-axis", "value-differences",
                                            "value-per-group", "value-slope-middle-vs-loose",
                                            "value-slope-tight-vs-loose", "value-vs-axis"}));
  for (const auto& name : svgs) {
    // A PDF on a paper column: 3.5 in × 2.625 in (252 × 189 pt).
    const std::string pdf = ReadText(dir_ + "/fig/" + name + ".pdf");
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u) << name;
    EXPECT_NE(pdf.find("/MediaBox [ 0 0 252 189 ]"), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(dir_ + "/fig/" + name + ".png")) << name;
    ExpectReadableLayout(Layout(name + ".svg"), name);
  }
}

TEST_F(SweepFigures, ANumericAxisIsSpacedByValueAndACategoricalOneIsNeverJoined) {
  // The tolerances 0.001, 0.01, 0.1 span two decades: drawn on a log axis, their ticks evenly apart.
  const SvgLayout axis = Layout("value-vs-axis.svg");
  const Ticks ticks = XTicks(axis);
  ASSERT_EQ(ticks.centres.size(), 3u);
  EXPECT_NEAR(ticks.centres[1] - ticks.centres[0], ticks.centres[2] - ticks.centres[1], 0.5);
  // The mean is a line over the numeric axis: a path spanning the values.
  EXPECT_GT(WidestPath(axis, "mean"), ticks.centres[2] - ticks.centres[0] - 1);
  // Per group (a group per tolerance: categories), the points and medians are never joined.
  for (const char* name : {"value-per-group.svg", "value-differences.svg"}) {
    const SvgLayout groups = Layout(name);
    const std::size_t categories = XTicks(groups).centres.size();
    ASSERT_GE(categories, 2u) << name;
    const double slot = groups.border.width() / static_cast<double>(categories);
    for (const auto& e : groups.elements) EXPECT_LT(WidestPath(groups, e.label), slot) << name << ": " << e.label;
  }
  // And against the seed, a categorical axis: points with interval bars, no line.
  const CommandResult r = RunGig("plot " + dir_ + "/out/sweep.json --axis seed --metric value -o " + dir_ + "/by-seed");
  ASSERT_EQ(r.status, 0) << r.output;
  const SvgLayout seeds = ReadSvgLayout(ReadText(dir_ + "/by-seed/value-vs-axis.svg"), FontMetrics(kFontPath));
  ExpectReadableLayout(seeds, "by seed");
  ASSERT_EQ(XTicks(seeds).centres.size(), 4u);
  const double slot = seeds.border.width() / 4;
  for (const auto& e : seeds.elements) EXPECT_LT(WidestPath(seeds, e.label), slot) << e.label;
}

TEST_F(SweepFigures, TheYLabelSpeaksTheGamesLanguageAndNIsShown) {
  // The game's words, as a point's run.json records them.
  const auto point = *fs::directory_iterator(dir_ + "/out/points");
  const Json run = Json::parse(ReadText(point.path().string() + "/run.json"));
  const std::string symbol = run["language"]["value_symbol"], name = run["language"]["value_name"];
  ASSERT_FALSE(symbol.empty());
  std::string expected = symbol + " (" + name + ")";
  // An ASCII apostrophe is drawn as a typographic one.
  for (std::size_t at = expected.find('\''); at != std::string::npos; at = expected.find('\'')) expected.replace(at, 1, "’");
  EXPECT_EQ(YLabelText(Layout("value-vs-axis.svg")), expected);
  EXPECT_EQ(YLabelText(Layout("value-differences.svg")), "Δ " + symbol);
  EXPECT_EQ(YLabelText(Layout("steps-per-group.svg")), "steps run");
  // n: 4 points per tolerance, 4 pairs per comparison.
  auto has = [&](const std::string& file, const std::string& text) {
    for (const auto& t : Layout(file).texts)
      if (t.text.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("value-vs-axis.svg", "n = 4 per value"));
  EXPECT_TRUE(has("value-per-group.svg", "n = 4 per group"));
  EXPECT_TRUE(has("value-slope-tight-vs-loose.svg", "n = 4 pairs"));
  EXPECT_TRUE(has("value-differences.svg", "n = 4 pairs per comparison"));
}

// 2 to 40 groups of long object values: no JSON on the figure, never an
// overlap, each label within its slot (wrapped, upright, shortened, or every k-th).
TEST_F(SweepFigures, LongAndManyCategoryLabelsStayReadable) {
  Json doc = Json::parse(ReadText(dir_ + "/out/sweep.json"));
  const Json base = doc["points"][0];
  for (int groups : {2, 5, 12, 40}) {
    Json values = Json::array(), points = Json::array();
    for (int g = 0; g < groups; ++g) {
      const Json v = {{"concept", "stackelberg"},
                      {"follower", {{"plugin", g % 2 ? "jamming-exact" : "jamming-greedy-iterative"}, {"budget", g}}}};
      values.push_back(v);
      Json p = base;
      p["id"] = "nowhere-" + std::to_string(g);
      p["axes"] = {{"design", v}};
      p["status"] = "converged";
      p["value"] = 0.1 * g;
      points.push_back(p);
    }
    Json d = doc;
    d.erase("pairing");
    d.erase("paired_statistics");
    d["axes"] = Json::array({{{"name", "design"}, {"kind", "set"}, {"path", "design"}, {"values", values}}});
    d["group_by"] = {"design"};
    d["metrics"] = {"value"};
    d["points"] = points;
    const std::string file = dir_ + "/long-" + std::to_string(groups) + ".json";
    WriteText(file, d.dump());
    const std::string out = dir_ + "/long-" + std::to_string(groups);
    const CommandResult r = RunGig("plot " + file + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* name : {"value-vs-axis.svg", "value-per-group.svg"}) {
      const std::string svg = ReadText(out + "/" + name);
      const SvgLayout l = ReadSvgLayout(svg, FontMetrics(kFontPath));
      ExpectReadableLayout(l, std::to_string(groups) + " groups, " + name);
      const Ticks ticks = XTicks(l);
      EXPECT_GE(ticks.centres.size(), std::min<std::size_t>(groups, 5)) << groups << " groups: too few labels";
      for (const auto& t : l.texts) {
        EXPECT_EQ(t.text.find_first_of("{}\"?"), std::string::npos) << groups << " groups: '" << t.text << "'";
      }
      // The words every value starts with go to the x label once; two groups have room for the rest whole.
      EXPECT_NE(svg.find(">design: stackelberg … · n = 1 per "), std::string::npos) << groups << " " << name;
      if (groups == 2) {
        std::vector<std::string> ticks;  // each tick's lines, joined
        std::map<double, std::string> by_x;
        for (const auto& t : l.texts)
          if (t.box.y0 > l.border.y1 && t.text.find("design") == std::string::npos)
            by_x[std::round(t.x)] += (by_x[std::round(t.x)].empty() ? "" : " ") + t.text;
        for (const auto& [x, text] : by_x) ticks.push_back(text);
        EXPECT_EQ(ticks, (std::vector<std::string>{"jamming-greedy-iterative budget 0", "jamming-exact budget 1"})) << name;
      }
    }
  }
}

// Values that differ in the seventh digit get tick numbers that differ too.
TEST_F(SweepFigures, NearlyEqualValuesHaveDistinctTickNumbers) {
  Json doc = Json::parse(ReadText(dir_ + "/out/sweep.json"));
  doc.erase("pairing");
  doc.erase("paired_statistics");
  doc["metrics"] = {"value"};
  for (std::size_t i = 0; i < doc["points"].size(); ++i) doc["points"][i]["value"] = 1.0 + 1e-7 * static_cast<double>(i % 4);
  WriteText(dir_ + "/near.json", doc.dump());
  const CommandResult r = RunGig("plot " + dir_ + "/near.json -o " + dir_ + "/near");
  ASSERT_EQ(r.status, 0) << r.output;
  const SvgLayout l = ReadSvgLayout(ReadText(dir_ + "/near/value-per-group.svg"), FontMetrics(kFontPath));
  ExpectReadableLayout(l, "nearly equal values");
  std::vector<std::string> y_ticks;  // right of the y label, left of the plot
  for (const auto& t : l.texts)
    if (t.rotate == 0 && t.box.x1 < l.border.x0) y_ticks.push_back(t.text);
  ASSERT_GE(y_ticks.size(), 3u);
  EXPECT_EQ(std::set<std::string>(y_ticks.begin(), y_ticks.end()).size(), y_ticks.size());
}

// The comparisons' names reach gnuplot as text only, and the page escaped.
TEST_F(SweepFigures, ComparisonNamesAreNeverGnuplotCode) {
  Json doc = Json::parse(ReadText(dir_ + "/out/sweep.json"));
  const std::string evil_a = "x'\nset output '" + dir_ + "/PWNED'\n", evil_b = "`touch " + dir_ + "/PWNED2` <b>";
  doc["pairing"]["comparisons"][0]["names"] = {evil_a, evil_b};
  for (auto& st : doc["paired_statistics"]) st["comparison"]["names"] = {evil_a, evil_b};
  WriteText(dir_ + "/evil.json", doc.dump());
  const CommandResult plot = RunGig("plot " + dir_ + "/evil.json -o " + dir_ + "/evil-fig");
  EXPECT_EQ(plot.status, 0) << plot.output;
  const CommandResult report = RunGig("report " + dir_ + "/evil.json -o " + dir_ + "/evil.html");
  EXPECT_EQ(report.status, 0) << report.output;
  for (const char* f : {"PWNED", "PWNED2"}) EXPECT_FALSE(fs::exists(dir_ + "/" + f)) << f;
  EXPECT_EQ(ReadText(dir_ + "/evil.html").find("<b>"), std::string::npos);
}

TEST_F(SweepFigures, TheReportShowsThePairedTableAndRendersInChromiumWithoutConsoleMessages) {
  const CommandResult r = RunGig("report " + dir_ + "/out/sweep.json -o " + dir_ + "/report.html");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string html = ReadText(dir_ + "/report.html");
  const Json doc = Json::parse(ReadText(dir_ + "/out/sweep.json"));
  ASSERT_NE(html.find("<h2>Paired comparisons</h2>"), std::string::npos);
  // One row per paired statistic, its numbers as sweep.json has them (6 digits).
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  for (const auto& st : doc["paired_statistics"]) {
    const std::string names = st["comparison"]["names"][0].get<std::string>() + " − " +
                              st["comparison"]["names"][1].get<std::string>();
    const std::string row = "<tr><td>" + names + "</td><td>all points</td>";
    const std::size_t at = html.find(row + "<td>" + (st["metric"] == "value" ? std::string("NashConv") : "steps run"));
    ASSERT_NE(at, std::string::npos) << names << " " << st["metric"];
    const std::string line = html.substr(at, html.find("</tr>", at) - at);
    EXPECT_NE(line.find("<td>" + std::to_string(st["pairs"].get<int>()) + "</td><td>" + num(st["mean"].get<double>()) +
                        "</td><td>[" + num(st["ci95_low"].get<double>()) + ", " + num(st["ci95_high"].get<double>()) + "]"),
              std::string::npos)
        << line;
    if (st["wilcoxon"]["p"].is_number())
      EXPECT_NE(line.find("<td>" + num(st["wilcoxon"]["p"].get<double>()) + " (exact)</td>"), std::string::npos) << line;
    EXPECT_NE(line.find("<td>" + std::to_string(st["a_better"].get<int>()) + "</td><td>" +
                        std::to_string(st["b_better"].get<int>()) + "</td><td>" + std::to_string(st["ties"].get<int>()) +
                        "</td>"),
              std::string::npos)
        << line;
  }
  const int figures = static_cast<int>(std::count_if(fs::directory_iterator(dir_ + "/fig"), fs::directory_iterator(),
                                                     [](const auto& e) { return e.path().extension() == ".svg"; }));
  const std::string chromium = FindChromium();
  if (chromium.empty())
    GTEST_SKIP() << "chromium not found on PATH: the browser test needs the Debian package chromium (.ci/install-deps "
                    "installs it); the report itself was checked above";
  // One start of the browser (seconds each): the page with a control
  // message appended, which the log must show, and nothing else.
  const std::string page = dir_ + "/report-with-control.html";
  std::string with_control = html;
  with_control.insert(with_control.rfind("</body>"), "<script>console.error('gig-control-message');</script>\n");
  WriteText(page, with_control);
  const BrowserRun dom = RunChromium(chromium, "--dump-dom file://" + fs::absolute(page).string(), dir_ + "/browser");
  if (dom.status != 0 || dom.out.find("<body") == std::string::npos)
    GTEST_SKIP() << "chromium is installed but cannot render here (exit status " << dom.status << "):\n" << dom.log;
  const auto messages = ConsoleMessages(dom.log);
  ASSERT_EQ(messages.size(), 1u) << "expected the control message alone:\n" << dom.log;
  EXPECT_NE(messages[0].find("gig-control-message"), std::string::npos) << messages[0];
  EXPECT_NE(dom.out.find("data-figures-shown=\"" + std::to_string(figures) + "/" + std::to_string(figures) + "\""),
            std::string::npos)
      << "figures not shown";
}

}  // namespace
}  // namespace gig::testing
