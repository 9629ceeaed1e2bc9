// Sweep files and their points: how axes combine, and that a bad axis is
// refused with its place in the sweep file before anything runs.
#include <gtest/gtest.h>

#include "sweep_file.h"
#include "sweep_plan.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using sweep::LoadSweepFile;
using sweep::MakePlan;

std::string Case1() { return ExamplePath("paper/case1.yaml"); }

std::string SweepFileWith(const std::string& name, const std::string& body) {
  const std::string dir = TempDir("plan-" + name);
  WriteText(dir + "/s.yaml", body);
  return dir + "/s.yaml";
}

// The ConfigError's text for a sweep file that must be refused.
std::string ErrorOf(const std::string& path) {
  try {
    LoadSweepFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPlan, ProductHasEveryCombinationLastAxisFastest) {
  const auto plan = MakePlan(LoadSweepFile(SweepFileWith("product",
      "config: " + Case1() + "\nset:\n  game.players[0].max_move: [0.1, 0.2, 0.3]\n  game.schedule.max_steps: [5, 9]\n")));
  ASSERT_EQ(plan.points.size(), 6u);
  EXPECT_EQ(plan.points[0].axes.dump(), R"({"game.players[0].max_move":0.1,"game.schedule.max_steps":5})");
  EXPECT_EQ(plan.points[1].axes.dump(), R"({"game.players[0].max_move":0.1,"game.schedule.max_steps":9})");
  EXPECT_EQ(plan.points[5].axes.dump(), R"({"game.players[0].max_move":0.3,"game.schedule.max_steps":9})");
  // Ids: the index, then a hash of the values; all different.
  EXPECT_EQ(plan.points[3].id.substr(0, 6), "p0003-");
  std::set<std::string> ids;
  for (const auto& p : plan.points) ids.insert(p.id);
  EXPECT_EQ(ids.size(), 6u);
}

TEST(SweepPlan, ZipTakesTheIthValuesTogetherAndRepeatMultiplies) {
  const auto plan = MakePlan(LoadSweepFile(SweepFileWith("zip",
      "config: " + Case1() + "\ncombine: zip\nrepeat: 2\nset:\n  game.players[0].max_move: [0.1, 0.2, 0.3]\n"
      "  game.schedule.max_steps: [5, 6, 7]\n")));
  ASSERT_EQ(plan.points.size(), 6u);  // 3 zipped × 2 repeats
  EXPECT_EQ(plan.points[0].axes.dump(), R"({"game.players[0].max_move":0.1,"game.schedule.max_steps":5,"repeat":0})");
  EXPECT_EQ(plan.points[1].axes.dump(), R"({"game.players[0].max_move":0.1,"game.schedule.max_steps":5,"repeat":1})");
  EXPECT_EQ(plan.points[4].axes.dump(), R"({"game.players[0].max_move":0.3,"game.schedule.max_steps":7,"repeat":0})");
}

TEST(SweepPlan, SeedsAreAnAxisOfTheirOwn) {
  const auto plan = MakePlan(LoadSweepFile(SweepFileWith("seeds",
      "config: " + ExamplePath("finite/commitment.yaml") + "\nseeds: {from: 3, to: 7, path: model.generate.seed}\n"
      "set:\n  game.schedule.max_steps: [2, 4]\n")));
  ASSERT_EQ(plan.points.size(), 10u);
  EXPECT_EQ(plan.points[0].axes["seed"], 3);
  EXPECT_EQ(plan.points[4].axes["seed"], 7);
  EXPECT_EQ(plan.points[5].axes["game.schedule.max_steps"], 4);
}

TEST(SweepPlan, BadSweepFilesNameTheFileTheLineAndTheKey) {
  EXPECT_NE(ErrorOf(SweepFileWith("empty", "config: " + Case1() + "\nset:\n  game.schedule.max_steps: []\n"))
                .find("s.yaml:3: set.game.schedule.max_steps: an empty grid"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("scalar", "config: " + Case1() + "\nset:\n  game.schedule.max_steps: 5\n"))
                .find("s.yaml:3: set.game.schedule.max_steps: expected a list of values"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("zipbad", "config: " + Case1() + "\ncombine: zip\nset:\n  a.b: [1, 2]\n  a.c: [1]\n"))
                .find("set.a.c: combine: zip needs axes of one length"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("both", "config: " + Case1() + "\ngenerator: {plugin: x}\nseeds: {from: 1, to: 2}\n"))
                .find("s.yaml:2: generator: give either `config` or `generator`"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("seeds", "config: " + Case1() + "\nseeds: {from: 5, to: 2, path: x}\n"))
                .find("s.yaml:2: seeds.to: expected a seed ≥ seeds.from (5), got 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("unknown", "config: " + Case1() + "\nrepaet: 2\n")).find("s.yaml:2: repaet: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("group", "config: " + Case1() + "\nset:\n  a.b: [1]\ngroup_by: [seed]\n"))
                .find("s.yaml:4: group_by[0]: 'seed' is not an axis; the axes are a.b"),
            std::string::npos);
  EXPECT_NE(ErrorOf(SweepFileWith("metric", "config: " + Case1() + "\nmetrics: [lambda]\n"))
                .find("s.yaml:2: metrics[0]: unknown metric 'lambda'"),
            std::string::npos);
}

// Through the command line: exit status 2, the value's line and key path,
// and nothing written: not even DIR.
void ExpectRefusedBeforeAnyPoint(const std::string& name, const std::string& set, const std::string& expected) {
  const std::string dir = TempDir("bad-" + name);
  WriteText(dir + "/s.yaml", "config: " + Case1() + "\nset:\n" + set);
  const CommandResult r = RunGig("sweep " + dir + "/s.yaml -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << name;
}

TEST(SweepCli, BadAxisFailsBeforeAnyPointRunsWithItsPlace) {
  ExpectRefusedBeforeAnyPoint("path", "  game.players[0].max_mvoe: [0.1]\n",
                              "s.yaml:3: set.game.players[0].max_mvoe[0]: value 0.1: game.players[0].max_mvoe: "
                              "unknown key 'max_mvoe'; did you mean 'max_move'?");
  ExpectRefusedBeforeAnyPoint("index", "  game.players[5].max_move: [0.1]\n",
                              "s.yaml:3: set.game.players[5].max_move[0]: game.players[5]: index 5 out of range");
  // The second value is the bad one: its own line.
  ExpectRefusedBeforeAnyPoint("type", "  game.schedule.max_steps:\n    - 5\n    - many\n",
                              "s.yaml:5: set.game.schedule.max_steps[1]: value many: game.schedule.max_steps: expected "
                              "an integer");
  ExpectRefusedBeforeAnyPoint("empty", "  game.schedule.max_steps: []\n", "s.yaml:3: set.game.schedule.max_steps: an empty grid");
}

}  // namespace
}  // namespace gig::testing
