// Generator parameters as sweep axes (`set: {generator.robots: [...]}`) and
// labels of axis values (`labels:`): each point's network has the robots its
// value asks for (read back from its run.json), the labels reach sweep.json,
// sweep.csv and summary.csv, the progress line shows labels or values cut
// short and stays under 200 characters, and bad axes or labels are refused
// at their key path.
#include <gtest/gtest.h>

#include <regex>

#include "sweep_table.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

// Characters of UTF-8 text: the bytes that start a code point.
std::size_t Chars(const std::string& text) {
  std::size_t n = 0;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

// The progress lines of a sweep's output: "[k/n] ...".
std::vector<std::string> ProgressLines(const std::string& output) {
  static const std::regex kProgress(R"(^\[[0-9]+/[0-9]+\] .*)");
  std::vector<std::string> out;
  for (const auto& line : Lines(output))
    if (std::regex_match(line, kProgress)) out.push_back(line);
  return out;
}

// Two layers of tiny complete networks, two steps: fast.
const char* kGenerator =
    "generator:\n  plugin: mas\n  layers: 2\n  robots: [3]\n  box: [0, 0, 4, 4]\n  links: complete\n"
    "  players: team\n  formulation: linearized\n  max_steps: 2\n";

std::string SweepFile(const std::string& dir, const std::string& body) {
  const std::string path = dir + "/s.yaml";
  WriteText(path, std::string(kGenerator) + body);
  return path;
}

CommandResult Sweep(const std::string& file, const std::string& out) {
  return RunGig("sweep " + file + " -o " + out, kTestPlugins);
}

TEST(SweepGeneratorAxes, RobotsPerValueWithLabels) {
  const std::string dir = TempDir("generator-axes");
  // Robots per layer, one value the same for both layers, one per layer.
  const std::vector<std::vector<int>> robots{{3}, {2, 4}};
  const std::vector<std::string> labels{"3 per layer", "2 then 4"};
  const std::string file = SweepFile(dir,
                                     "seeds: {from: 1, to: 2}\n"
                                     "set:\n  generator.robots: [[3], [2, 4]]\n"
                                     "labels:\n  generator.robots: [\"3 per layer\", \"2 then 4\"]\n");
  const CommandResult r = Sweep(file, dir + "/out");
  ASSERT_EQ(r.status, 0) << r.output;

  const std::string csv = ReadText(dir + "/out/sweep.csv");
  EXPECT_EQ(Cells(Lines(csv)[0])[3], "generator.robots label");
  const auto ids = Column(csv, "id"), label_cells = Column(csv, "generator.robots label");
  ASSERT_EQ(ids.size(), 4u);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::size_t v = i / 2;  // product: the seed varies fastest
    EXPECT_EQ(label_cells[i], labels[v]);
    const Json run = Json::parse(ReadText(dir + "/out/points/" + ids[i] + "/run.json"));
    const Json& layers = run["config"]["model"]["layers"];
    ASSERT_EQ(layers.size(), 2u) << ids[i];
    for (std::size_t l = 0; l < 2; ++l)
      EXPECT_EQ(layers[l]["robots"].size(), static_cast<std::size_t>(robots[v][robots[v].size() == 1 ? 0 : l]))
          << ids[i] << " layer " << l;
  }
  // Two seeds of one robots value are different networks; one seed of two values too.
  auto positions = [&](std::size_t i) {
    return Json::parse(ReadText(dir + "/out/points/" + ids[i] + "/run.json"))["config"]["model"]["layers"][0]["robots"];
  };
  EXPECT_NE(positions(0), positions(1));

  const Json sweep = Json::parse(ReadText(dir + "/out/sweep.json"));
  ASSERT_EQ(sweep["axes"][0]["name"], "generator.robots");
  EXPECT_EQ(sweep["axes"][0]["labels"], Json(labels));
  EXPECT_EQ(sweep["axes"][0]["generator_key"], "robots");
  EXPECT_FALSE(sweep["axes"][1].contains("labels"));  // the seed axis has none

  const std::string summary = ReadText(dir + "/out/summary.csv");
  EXPECT_EQ(Cells(Lines(summary)[0])[1], "generator.robots label");
  EXPECT_EQ(Column(summary, "generator.robots label")[0], labels[0]);

  const auto lines = ProgressLines(r.output);
  ASSERT_EQ(lines.size(), 4u) << r.output;
  for (const auto& line : lines) {
    EXPECT_LT(Chars(line), 200u) << line;
    EXPECT_EQ(line.find("[2,4]"), std::string::npos) << line;  // the label, not the value
  }
  EXPECT_NE(lines[2].find("generator.robots=2 then 4, seed=1"), std::string::npos) << lines[2];
}

TEST(SweepGeneratorAxes, LongValuesWithoutLabelsAreCutShort) {
  const std::string dir = TempDir("generator-axes-long");
  const std::string anticipates = "{concept: stackelberg, follower: {plugin: jamming-exact, budget: 1}}";
  const std::string file = SweepFile(dir,
                                     "seeds: {from: 1, to: 1}\n"
                                     "set:\n  generator.robots: [[3, 3], [2, 3]]\n"
                                     "  game.players[0].anticipates: [none, " + anticipates + "]\n"
                                     "  assess: [{plugin: jamming-exact, budget: 1}]\n"
                                     "  generator.box: [[0, 0, 4.000000000001, 4.000000000001]]\n");
  const CommandResult r = Sweep(file, dir + "/out");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto lines = ProgressLines(r.output);
  ASSERT_EQ(lines.size(), 4u) << r.output;
  for (const auto& line : lines) {
    EXPECT_LT(Chars(line), 200u) << line;
    EXPECT_NE(line.find("…"), std::string::npos) << line;  // the axes text is cut
  }
  // The long value is never printed whole, on the progress line or in the table.
  const std::string whole = Json::parse(R"({"concept":"stackelberg","follower":{"plugin":"jamming-exact","budget":1}})").dump();
  EXPECT_EQ(r.output.find(whole), std::string::npos) << r.output;
  // No labels: sweep.csv has exactly the columns it had.
  EXPECT_EQ(Lines(ReadText(dir + "/out/sweep.csv"))[0],
            "index,id,generator.robots,game.players[0].anticipates,assess,generator.box,seed,status,value,"
            "follower_value,steps,solves,solver_failures,wall_seconds,epsilon,error");
}

TEST(SweepGeneratorAxes, PairedSummaryHasALabelCellUnderEveryLabelColumn) {
  const std::string dir = TempDir("generator-axes-paired");
  const std::string file = SweepFile(dir,
                                     "seeds: {from: 1, to: 2}\n"
                                     "set:\n  generator.robots: [[3], [4]]\n"
                                     "  game.players[0].anticipates: [none, {concept: stackelberg, follower: "
                                     "{plugin: jamming-exact, budget: 1}}]\n"
                                     "  assess: [{plugin: jamming-exact, budget: 1}]\n"
                                     "labels:\n  generator.robots: [three, four]\n"
                                     "  game.players[0].anticipates: [naive design, secure design]\n"
                                     "group_by: [generator.robots, \"game.players[0].anticipates\"]\n"
                                     "pair_by: seed\ncompare: {axis: \"game.players[0].anticipates\", names: [naive, secure], pairs: [[secure, naive]]}\n");
  const CommandResult r = Sweep(file, dir + "/out");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto lines = Lines(ReadText(dir + "/out/summary.csv"));
  const auto header = Cells(lines[0]);
  ASSERT_GE(header.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + 4),
            (std::vector<std::string>{"generator.robots", "generator.robots label", "game.players[0].anticipates",
                                      "game.players[0].anticipates label"}));
  std::size_t paired_rows = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto cells = Cells(lines[i]);
    ASSERT_EQ(cells.size(), header.size()) << lines[i];
    EXPECT_EQ(cells[1], cells[0] == "[3]" ? "three" : "four") << lines[i];
    // A paired row is split by robots only: the compare axis's cells are empty.
    if (cells[2].empty()) {
      ++paired_rows;
      EXPECT_EQ(cells[3], "") << lines[i];
    } else {
      EXPECT_EQ(cells[3], cells[2] == "none" ? "naive design" : "secure design") << lines[i];
    }
  }
  EXPECT_EQ(paired_rows, 2u * 4u);  // two robots values × the four default metrics
}

TEST(SweepGeneratorAxes, AxesTextCutsEveryValueAndTheWhole) {
  sweep::SweepFile file;
  sweep::Axis a;
  a.name = "model.name";
  a.values = {YAML::Node(std::string(300, 'x')), YAML::Node(std::string(300, 'y'))};
  a.labels = {"short", "ünïcode label"};
  sweep::Axis b;
  b.name = "game.players[0].anticipates";
  b.values = {YAML::Load("{concept: stackelberg, follower: {plugin: jamming-exact, budget: 1, more: [1, 2, 3]}}")};
  file.axes = {a, b};
  const Json axes = {{"model.name", std::string(300, 'y')}, {"game.players[0].anticipates", ToJson(b.values[0])}};
  const std::string text = sweep::AxesText(file, axes);
  EXPECT_LE(Chars(text), sweep::kMaxAxesChars);
  EXPECT_EQ(text.rfind("model.name=ünïcode label, game.players[0].anticipates=", 0), 0u) << text;
  const std::string value = sweep::ShortValueText(file, b.name, axes[b.name]);
  EXPECT_EQ(Chars(value), sweep::kMaxValueChars) << value;
  EXPECT_EQ(value.substr(value.size() - std::string("…").size()), "…");
  EXPECT_EQ(value.substr(0, 20), ToJson(b.values[0]).dump().substr(0, 20));
  EXPECT_EQ(sweep::ShortValueText(file, a.name, axes["model.name"]), "ünïcode label");
}

TEST(SweepGeneratorAxes, BadAxesAndLabelsAreRefusedAtTheirKeyPath) {
  const std::string dir = TempDir("generator-axes-bad");
  auto error_of = [&](const std::string& body) {
    const CommandResult r = Sweep(SweepFile(dir, body), dir + "/out-bad");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out-bad/points")) << r.output;
    return r.output;
  };
  const std::string seeds = "seeds: {from: 1, to: 2}\n";
  std::string e = error_of(seeds + "set:\n  generator.robotz: [[3]]\n");
  EXPECT_NE(e.find("set.generator.robotz: 'robotz' is not a key of generator 'mas'; its keys: "), std::string::npos) << e;
  EXPECT_NE(e.find("robots"), std::string::npos) << e;
  EXPECT_NE(e.find("layers"), std::string::npos) << e;
  e = error_of(seeds + "set:\n  generator.robots: [[3], [-1]]\n");
  EXPECT_NE(e.find("set.generator.robots[1]: value [-1]: generator.robots"), std::string::npos) << e;
  e = error_of(seeds + "set:\n  generator.plugin: [mas]\n");
  EXPECT_NE(e.find("set.generator.plugin: the generator's plugin cannot be an axis"), std::string::npos) << e;
  e = error_of(seeds + "set:\n  generator.robots: [[3], [4]]\nlabels:\n  generator.robots: [one]\n");
  EXPECT_NE(e.find("labels.generator.robots: expected a list of 2 labels, one per value of set.generator.robots, got 1"),
            std::string::npos) << e;
  e = error_of(seeds + "set:\n  generator.robots: [[3], [4]]\nlabels:\n  generator.robots: [one, \"\"]\n");
  EXPECT_NE(e.find("labels.generator.robots[1]: expected a non-empty label"), std::string::npos) << e;
  e = error_of(seeds + "set:\n  generator.robots: [[3], [4]]\nlabels:\n  generator.robots: [one, one]\n");
  EXPECT_NE(e.find("labels.generator.robots[1]: the label 'one' is given twice"), std::string::npos) << e;
  e = error_of(seeds + "set:\n  generator.robots: [[3], [4]]\nlabels:\n  robots: [a, b]\n");
  EXPECT_NE(e.find("labels.robots: 'robots' is not an axis; the axes are generator.robots, seed"), std::string::npos) << e;

  // From a base config there is no generator section to vary.
  const std::string config = dir + "/c.yaml";
  WriteText(config, "set:\n  generator.robots: [[3]]\nconfig: " + ExamplePath("paper/case1.yaml") + "\n");
  const CommandResult r = Sweep(config, dir + "/out-config");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("set.generator.robots: a `generator.*` axis varies the sweep file's `generator:` section, "
                          "and this sweep has none"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace gig::testing
