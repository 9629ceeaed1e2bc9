// gig plot and gig report of a sweep.json: the figures and the page, and a
// hand-edited sweep.json whose axis name is gnuplot code draws it as text.
#include <gtest/gtest.h>

#include <algorithm>

#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

TEST(SweepPlot, DrawsEachMetricAgainstTheAxisAndPerGroupAndReportsTheCampaign) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string dir = TempDir("sweep-plot");
  ASSERT_EQ(RunGig("sweep " + GeneratorSweep(dir, 4) + " -o " + dir + "/out -q", kTestPlugins).status, 0);
  const CommandResult plot = RunGig("plot " + dir + "/out/sweep.json -o " + dir + "/fig");
  ASSERT_EQ(plot.status, 0) << plot.output;
  for (const char* f : {"value-vs-axis.svg", "value-per-group.svg", "steps-vs-axis.png"})
    EXPECT_TRUE(fs::exists(dir + "/fig/" + f)) << f;
  // The band is drawn: the SVG's elements are labelled.
  EXPECT_NE(ReadText(dir + "/fig/value-vs-axis.svg").find("interval band"), std::string::npos);
  const CommandResult report = RunGig("report " + dir + "/out/sweep.json -o " + dir + "/report.html");
  ASSERT_EQ(report.status, 0) << report.output;
  const std::string html = ReadText(dir + "/report.html");
  EXPECT_NE(html.find("Student t, n=4"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("game.schedule.tolerance"), std::string::npos);
}

TEST(SweepPlot, AxisAndMetricChooseWhatIsDrawnAndAreCheckedAgainstTheSweep) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string dir = TempDir("sweep-plot-select");
  ASSERT_EQ(RunGig("sweep " + GeneratorSweep(dir, 3) + " -o " + dir + "/out -q", kTestPlugins).status, 0);
  const std::string sweep = dir + "/out/sweep.json";
  const CommandResult plot = RunGig("plot " + sweep + " --axis seed --metric value -o " + dir + "/fig");
  ASSERT_EQ(plot.status, 0) << plot.output;
  std::vector<std::string> svgs;
  for (const auto& e : fs::directory_iterator(dir + "/fig"))
    if (e.path().extension() == ".svg") svgs.push_back(e.path().filename().string());
  std::sort(svgs.begin(), svgs.end());
  EXPECT_EQ(svgs, (std::vector<std::string>{"value-per-group.svg", "value-vs-axis.svg"}));
  // Drawn against the seed: its name is the x label, with n.
  EXPECT_NE(ReadText(dir + "/fig/value-vs-axis.svg").find(">seed · n = 2 per value<"), std::string::npos);

  CommandResult bad = RunGig("plot " + sweep + " --axis sed -o " + dir + "/fig2");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--axis: 'sed' is no axis of"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("seed"), std::string::npos) << bad.output;
  bad = RunGig("report " + sweep + " --metric lambda -o " + dir + "/r.html");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--metric: 'lambda' is not aggregated in"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir + "/fig2"));
  EXPECT_FALSE(fs::exists(dir + "/r.html"));
  // On a run, the options have no meaning: refused, not ignored.
  const std::string point = (*fs::directory_iterator(dir + "/out/points")).path().string();
  bad = RunGig("plot " + point + "/run.json --metric value -o " + dir + "/fig3");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("are for a sweep's sweep.json"), std::string::npos) << bad.output;
}

TEST(SweepPlot, AnAxisNameIsNeverGnuplotCode) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string dir = TempDir("sweep-plot-hostile");
  ASSERT_EQ(RunGig("sweep " + GeneratorSweep(dir, 3) + " -o " + dir + "/out -q", kTestPlugins).status, 0);
  Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  const std::string evil = "x'\nset output '" + dir + "/PWNED'\n`touch " + dir + "/PWNED2` <b>";
  doc["axes"][0]["name"] = evil;
  doc["group_by"] = {evil};
  for (auto& p : doc["points"]) {
    p["axes"][evil] = "v'; system('touch " + dir + "/PWNED3')";
    p["axes"].erase("game.schedule.tolerance");
  }
  WriteText(dir + "/evil.json", doc.dump());
  const CommandResult plot = RunGig("plot " + dir + "/evil.json -o " + dir + "/fig");
  EXPECT_EQ(plot.status, 0) << plot.output;
  const CommandResult report = RunGig("report " + dir + "/evil.json -o " + dir + "/r.html");
  EXPECT_EQ(report.status, 0) << report.output;
  for (const char* f : {"PWNED", "PWNED2", "PWNED3"}) EXPECT_FALSE(fs::exists(dir + "/" + f)) << f;
  EXPECT_EQ(ReadText(dir + "/r.html").find("<b>"), std::string::npos);  // escaped
  // A sweep.json with a metric that is no number is refused, naming the key.
  doc["points"][1]["value"] = "high";
  WriteText(dir + "/bad.json", doc.dump());
  const CommandResult bad = RunGig("plot " + dir + "/bad.json -o " + dir + "/fig2");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("points[1].value"), std::string::npos) << bad.output;
}

// A sweep where no point finished has nothing to plot: said plainly (exit 2,
// counting the points by status), not gnuplot's complaint about NaN.
TEST(SweepPlot, ASweepWithNoFinishedPointHasNothingToPlotExit2) {
  const std::string dir = TempDir("sweep-plot-nothing");
  ASSERT_EQ(RunGig("sweep " + GeneratorSweep(dir, 2) + " -o " + dir + "/out -q", kTestPlugins).status, 0);
  Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  ASSERT_EQ(doc["points"].size(), 4u);
  for (std::size_t i = 0; i < doc["points"].size(); ++i) {
    doc["points"][i]["status"] = i == 0 ? "interrupted" : "failed";
    for (const char* m : {"value", "steps"}) doc["points"][i][m] = nullptr;
  }
  WriteText(dir + "/none.json", doc.dump());
  for (const std::string command : {"plot", "report"}) {
    const CommandResult r = RunGig(command + " " + dir + "/none.json -o " + dir + "/out-" + command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.output;
    EXPECT_NE(r.output.find("nothing to plot: no point of " + dir + "/none.json finished with a value of value, steps "
                            "(4 points: 1 interrupted, 3 failed)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("gnuplot"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out-" + command));
  }
}

TEST(SweepPlot, APointStatusGigSweepNeverWritesIsRefusedNamingTheFileAndTheValue) {
  const std::string dir = TempDir("sweep-plot-status");
  ASSERT_EQ(RunGig("sweep " + GeneratorSweep(dir, 2) + " -o " + dir + "/out -q", kTestPlugins).status, 0);
  Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  doc["points"][2]["status"] = "converged!";
  WriteText(dir + "/odd.json", doc.dump());
  const CommandResult r = RunGig("plot " + dir + "/odd.json -o " + dir + "/fig");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(dir + "/odd.json: points[2].status: expected converged, step-limit, solver-failures, "
                                "aborted, failed, interrupted or pending, got 'converged!'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/fig"));
}

}  // namespace
}  // namespace gig::testing
