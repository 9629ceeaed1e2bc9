// The gig program as a user runs it: outputs, overrides, plugin listing, and
// bad input (clear error with key path and line, exit status 2, nothing
// written).
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string Case1Text() { return ReadFile(ExamplePath("paper/case1.yaml")); }

// Writes case 1 with `from` replaced by `to` (which must occur) and returns
// the file's path.
std::string WriteVariant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = Case1Text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "case1.yaml no longer contains: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = TempDir("cfg-" + name) + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

int LineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

struct BadInputCase {
  std::string name;
  std::string from, to;       // edit of case1.yaml
  std::string line_marker;    // text on the line the error must name
  std::string expected;       // part of the message
};

void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, FailsWithPathLineAndExitStatus2AndWritesNothing) {
  const BadInputCase& c = GetParam();
  const std::string cfg = WriteVariant(c.name, c.from, c.to);
  const std::string out = TempDir("out-" + c.name) + "/result";
  CommandResult r = RunGig("run " + cfg + " -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(c.expected));
  if (c.line_marker.empty()) {
    // Where the parser noticed the problem: any line, but a line.
    EXPECT_TRUE(std::regex_search(r.output, std::regex(cfg + ":[0-9]+: "))) << r.output;
  } else {
    const int line = LineOf(cfg, c.line_marker);
    ASSERT_GT(line, 0);
    EXPECT_THAT(r.output, HasSubstr(cfg + ":" + std::to_string(line) + ":")) << r.output;
  }
  EXPECT_FALSE(fs::exists(out)) << "output written despite the error";
}

INSTANTIATE_TEST_SUITE_P(
    Case1Variants, BadInput,
    ::testing::Values(
        BadInputCase{"invalid_yaml", "cross_layer: {links: complete, min_distance: 1.2}",
                     "cross_layer: {links: complete, min_distance: 1.2", "",
                     "invalid YAML"},
        BadInputCase{"unknown_key", "      max_move: 0.2\n      formulation: paper\n      anticipates:\n        concept: stackelberg\n        follower: {plugin: jamming-exact, budget: 1, targets: all}\n    - name: P2",
                     "      max_mvoe: 0.2\n      formulation: paper\n      anticipates:\n        concept: stackelberg\n        follower: {plugin: jamming-exact, budget: 1, targets: all}\n    - name: P2",
                     "max_mvoe", "game.players[0].max_mvoe: unknown key 'max_mvoe'; did you mean 'max_move'?"},
        BadInputCase{"too_close", "robots: [[3, 1], [3, 2]]", "robots: [[3, 1], [3, 1.5]]",
                     "[[3, 1], [3, 1.5]]", "model.layers[0].robots[1]: robot uav.2"},
        BadInputCase{"missing_robot", "[5, 6], [3, 4]]", "[5, 6], [3, 7]]", "[3, 7]]",
                     "model.layers[1].links[6][1]: no robot 7 in layer 'ugv'"},
        BadInputCase{"period_zero", "      period: 2", "      period: 0", "period: 0",
                     "game.players[0].period: expected an integer ≥ 1, got 0"},
        BadInputCase{"negative_budget",
                     "follower: {plugin: jamming-exact, budget: 1, targets: all}\n    - name: P2",
                     "follower: {plugin: jamming-exact, budget: -1, targets: all}\n    - name: P2",
                     "budget: -1", "game.players[0].anticipates.follower.budget: expected an integer ≥ 1, got -1"},
        BadInputCase{"budget_too_large",
                     "follower: {plugin: jamming-exact, budget: 1, targets: all}\n    - name: P2",
                     "follower: {plugin: jamming-exact, budget: 13, targets: cross-layer}\n    - name: P2",
                     "budget: 13", "game.players[0].anticipates.follower.budget: expected an integer ≤ 12"},
        BadInputCase{"unknown_plugin", "plugin: jamming-exact, budget: 1", "plugin: jamming-exakt, budget: 1",
                     "jamming-exakt", "did you mean 'jamming-exact'?"},
        BadInputCase{"event_unknown_robot", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - plugin: gps-spoofing\n    start: 9\n    duration: 6\n"
                     "    robot: ugv.9\n    offset: {upper: [0.2, 0, 0]}\n",
                     "robot: ugv.9", "events[0].robot: no robot 'ugv.9'"},
        BadInputCase{"event_after_max_steps", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - plugin: gps-spoofing\n    start: 80\n    duration: 6\n"
                     "    robot: max-degree\n    offset: {upper: [0.2, 0, 0]}\n",
                     "start: 80", "events[0].start: the event starts at step 80, after the run's last step (max_steps = 70)"},
        BadInputCase{"event_max_degree_on_empty_layer", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - {plugin: robot-failure, start: 2, robot: uav.1}\n"
                     "  - {plugin: robot-failure, start: 3, robot: uav.2}\n  - plugin: gps-spoofing\n"
                     "    start: 9\n    duration: 6\n    robot: max-degree\n    layer: uav\n"
                     "    offset: {upper: [0.2, 0, 0]}\n",
                     "layer: uav", "events[2].layer: max-degree on an empty layer: no robot of layer 'uav'"},
        BadInputCase{"event_lower_above_upper", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - plugin: gps-spoofing\n    start: 9\n    duration: 6\n"
                     "    robot: max-degree\n    offset: {lower: [0.3, 0, 0], upper: [0.2, 0, 0]}\n",
                     "offset:", "events[0].offset.lower: lower > upper for coordinate x: 0.3 > 0.2"},
        BadInputCase{"event_budget_too_large", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - plugin: jamming\n    start: 3\n"
                     "    attacker: {plugin: jamming-exact, budget: 13, targets: cross-layer}\n",
                     "budget: 13", "events[0].attacker.budget: expected an integer ≤ 12"},
        // Names are identifiers; any text is UTF-8.
        BadInputCase{"player_name_with_space", "    - name: P1", "    - name: \"P 1\"", "P 1",
                     "game.players[0].name: expected a name of 1 to 128 characters"},
        BadInputCase{"player_name_too_long", "    - name: P1", "    - name: " + std::string(129, 'p'),
                     "ppppp", "game.players[0].name: expected a name"},
        BadInputCase{"layer_name_not_a_name", "    - name: uav", "    - name: \"u/v\"", "u/v",
                     "model.layers[0].name: expected a name"},
        BadInputCase{"event_name_not_a_name", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - {plugin: robot-failure, start: 2, "
                     "robot: uav.1, name: \"a;b\"}\n",
                     "a;b", "events[0].name: expected a name"},
        BadInputCase{"name_not_utf8", "    - name: P1", "    - name: \"P\xff\"", "P\xff",
                     "not valid UTF-8"},
        // Numbers are finite and coordinates bounded.
        BadInputCase{"position_inf", "robots: [[3, 1], [3, 2]]", "robots: [[3, 1], [3, .inf]]",
                     "[3, .inf]", "model.layers[0].robots[1][1]: expected a number in [-1000000, 1000000], got .inf"},
        BadInputCase{"position_huge", "robots: [[3, 1], [3, 2]]", "robots: [[3, 1], [1e308, 2]]",
                     "[1e308, 2]", "model.layers[0].robots[1][0]: expected a number in [-1000000, 1000000], got 1e308"},
        BadInputCase{"altitude_inf", "altitude: 1.2", "altitude: .inf", "altitude: .inf",
                     "model.layers[0].altitude: expected a number in [-1000000, 1000000]"},
        BadInputCase{"min_distance_overflow", "min_distance: 1.0", "min_distance: 1e999",
                     "min_distance: 1e999", "model.layers[0].min_distance: expected a number in [0, 1000000], got 1e999"},
        BadInputCase{"max_move_inf", "      max_move: 0.2\n      formulation: paper\n      anticipates",
                     "      max_move: .inf\n      formulation: paper\n      anticipates", "max_move: .inf",
                     "game.players[0].max_move: expected a number in (0, 1000000], got .inf"},
        BadInputCase{"c2_inf", "c2: 6.0", "c2: .inf", "c2: .inf",
                     "model.weight.c2: expected a number, got .inf (numbers must be finite)"},
        BadInputCase{"tolerance_inf", "tolerance: 1.0e-6", "tolerance: .inf", "tolerance: .inf",
                     "game.schedule.tolerance: expected a number ≥ 0, got .inf (numbers must be finite)"},
        BadInputCase{"max_steps_huge", "max_steps: 70", "max_steps: 2147483647", "max_steps: 2147483647",
                     "game.schedule.max_steps: expected an integer in [1, 1000000], got 2147483647"},
        BadInputCase{"spoofing_offset_inf", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - plugin: gps-spoofing\n    start: 9\n    duration: 6\n"
                     "    robot: max-degree\n    offset: {upper: [.inf, 0, 0]}\n",
                     "offset:", "events[0].offset.upper[0]: expected a number in [-1000000, 1000000], got .inf"},
        // Integers: 64-bit reading, the target's range, sums that overflow.
        BadInputCase{"event_start_beyond_int", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - {plugin: robot-failure, start: 1000000000000, robot: uav.1}\n",
                     "start: 1000000000000", "events[0].start: expected an integer ≥ 1, got 1000000000000"},
        BadInputCase{"event_duration_overflows", "solver: {plugin: csdp}",
                     "solver: {plugin: csdp}\nevents:\n  - plugin: gps-spoofing\n    start: 9\n"
                     "    duration: 2147483647\n    robot: max-degree\n    offset: {upper: [0.2, 0, 0]}\n",
                     "duration: 2147483647", "events[0].duration: start + duration = 2147483656"},
        // Aliases: cycles and bombs stop at load, naming the key.
        BadInputCase{"alias_cycle", "solver: {plugin: csdp}", "solver: &s [*s]", "solver: &s",
                     "solver[0]: an alias refers to a node that contains it (a cycle)"},
        BadInputCase{"alias_bomb", "robots: [[3, 1], [3, 2]]",
                     "robots:\n        - &a [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n        - &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                     "        - &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n        - &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
                     "        - &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n        - &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
                     "        - &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]\n        - &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g]\n"
                     "        - &i [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]\n        - &j [*i, *i, *i, *i, *i, *i, *i, *i, *i, *i]\n",
                     "", "the document expands to more than 1000000 nodes"},
        // A plugin section written as the plugin's name keeps its line.
        BadInputCase{"shorthand_solver_typo", "solver: {plugin: csdp}", "solver: cdsp", "solver: cdsp",
                     "solver.plugin: "}),
    [](const auto& info) { return info.param.name; });

// A market with a solver or an anticipation its players cannot use is
// refused when the run is composed: exit 2 with the key path, nothing written.
TEST(Cli, MarketWithAConicSolverIsABadInputError) {
  const std::string out = TempDir("out-market-csdp") + "/result";
  const std::string cfg = ExamplePath("markets/stackelberg.yaml");
  CommandResult r = RunGig("run " + cfg + " --set solver.plugin=csdp -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("solver.plugin: 'csdp' is a conic solver; player 'L'"));
  EXPECT_FALSE(fs::exists(out)) << "output written despite the error";
}

TEST(Cli, MarketFirmEnumeratingItsFollowerIsABadInputError) {
  const std::string out = TempDir("out-market-enum") + "/result";
  const std::string cfg = ExamplePath("markets/stackelberg.yaml");
  CommandResult r = RunGig("run " + cfg +
                           " --set game.players[0].anticipates.anticipation=enumerate -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("game.players[0].anticipates.anticipation: "));
  EXPECT_THAT(r.output, HasSubstr("use its reaction (anticipation: reaction)"));
  EXPECT_FALSE(fs::exists(out)) << "output written despite the error";
}

TEST(Cli, RunWithoutFileRunsEmbeddedCase1AndWritesResults) {
  const std::string out = TempDir("embedded") + "/out";
  CommandResult r = RunGig("run -o " + out + " --set game.schedule.max_steps=4");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("steps: 4"));
  EXPECT_THAT(r.output, HasSubstr("final lambda2 under the worst anticipated attack"));
  const Json run = Json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(run["format"], "gig-run");
  EXPECT_EQ(run["steps"].size(), 5u);  // step 0 and steps 1..4
  EXPECT_EQ(run["config"]["game"]["schedule"]["max_steps"], 4);
  // Every default filled in: keys the file does not set appear in the echo.
  EXPECT_EQ(run["config"]["model"]["weight"]["cap_below_c1"], false);
  EXPECT_EQ(run["config"]["game"]["players"][0]["anticipates"]["anticipation"], "scenarios");
  const Json& step4 = run["steps"][4];
  for (const char* key : {"lambda2", "follower_value", "follower_action", "positions", "moves"})
    EXPECT_TRUE(step4.contains(key)) << key;
  const Json& move = step4["moves"][0];
  for (const char* key : {"player", "value", "status", "iterations", "seconds"})
    EXPECT_TRUE(move.contains(key)) << key;
  EXPECT_EQ(move["status"], "optimal");
  EXPECT_GT(move["iterations"].get<int>(), 0);
  const std::string csv = ReadFile(out + "/steps.csv");
  EXPECT_THAT(csv, HasSubstr("step,lambda2,follower_value,follower_action"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);  // header + 5 steps
  EXPECT_FALSE(fs::exists(out + "/run.json.tmp"));
}

TEST(Cli, SetOverridesAPlayerParameter) {
  const std::string out = TempDir("set") + "/out";
  CommandResult r = RunGig("run " + ExamplePath("paper/case1.yaml") + " -o " + out +
                           " --set game.schedule.max_steps=2 --set game.players[0].max_move=0.05");
  ASSERT_EQ(r.status, 0) << r.output;
  const Json run = Json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(run["config"]["game"]["players"][0]["max_move"], 0.05);
  EXPECT_LE(run["steps"][2]["moves"][0]["move_size"].get<double>(), 0.05 + 1e-7);
}

TEST(Cli, SolverFailuresAreRecordedWarnedAndGiveExitStatus3) {
  // One interior-point iteration cannot reach the optimum: every solve stops
  // at the iteration limit; each player then stays where it is.
  const std::string out = TempDir("fail") + "/out";
  CommandResult r = RunGig("run -o " + out + " --set game.schedule.max_steps=4 --set solver.maxiter=1");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: step 2: P1's solve failed (iteration-limit"));
  const Json run = Json::parse(ReadFile(out + "/run.json"));
  EXPECT_EQ(run["status"], "solver-failures");
  EXPECT_EQ(run["summary"]["solver_failures"].get<int>(), 3);  // P1 at 2 and 4, P2 at 4
  for (const auto& step : run["steps"])
    EXPECT_EQ(step["positions"], run["steps"][0]["positions"]);
}

TEST(Cli, SimultaneousOrderAppliesEveryDueMoveInOneStep) {
  const std::string out = TempDir("simultaneous") + "/out";
  CommandResult r = RunGig("run -o " + out +
                           " --set game.schedule.order=simultaneous --set game.schedule.max_steps=4");
  ASSERT_EQ(r.status, 0) << r.output;
  const Json run = Json::parse(ReadFile(out + "/run.json"));
  const Json& step4 = run["steps"][4];
  ASSERT_EQ(step4["moves"].size(), 2u);
  // Applied together, the two moves account for the whole change of step 4.
  const Json& before = run["steps"][3]["positions"];
  const Json& robots = run["model"]["robots"];
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string id = robots[i];
    const Json& mover = step4["moves"][id.rfind("uav", 0) == 0 ? 0 : 1]["move"];
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(step4["positions"][i][c].get<double>(),
                  before[i][c].get<double>() + mover[id][c].get<double>(), 1e-12);
  }
}

TEST(Cli, BadOverrideIsABadInputError) {
  CommandResult r = RunGig("run --set game.players[5].max_move=1 -o " + TempDir("badset"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("out of range"));
}

TEST(Cli, PluginsListsEveryBuiltInPluginFromItsManifest) {
  CommandResult r = RunGig("plugins");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"csdp", "nash", "stackelberg", "mas-connectivity", "mas-operator",
                           "exponential-decay", "jamming-exact"})
    EXPECT_THAT(r.output, HasSubstr(name));
  // Solvers are listed with their family, the family's default marked.
  EXPECT_THAT(r.output, ::testing::ContainsRegex("auto +solver +[0-9.]+ +\\[conic, default\\] "));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("csdp +solver +[0-9.]+ +\\[conic\\] "));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("sdpa +solver +[0-9.]+ +\\[conic\\] "));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("ipopt +solver +[0-9.]+ +\\[nonlinear, default\\] "));
  EXPECT_THAT(RunGig("plugins ipopt").output, HasSubstr("ipopt (solver, nonlinear family, its default"));
}

TEST(Cli, PluginsNameShowsParametersWithTypesAndDefaults) {
  CommandResult r = RunGig("plugins jamming-exact");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("budget"));
  EXPECT_THAT(r.output, HasSubstr("int"));
  EXPECT_THAT(r.output, HasSubstr("default: 1"));
  EXPECT_THAT(r.output, HasSubstr("targets"));
  EXPECT_EQ(RunGig("plugins no-such-plugin").status, 2);
}

TEST(Cli, HelpDocumentsEachSubcommand) {
  EXPECT_THAT(RunGig("--help").output, HasSubstr("run [FILE]"));
  EXPECT_THAT(RunGig("run --help").output, HasSubstr("--set"));
  EXPECT_THAT(RunGig("plugins --help").output, HasSubstr("parameters"));
  EXPECT_THAT(RunGig("--help").output, HasSubstr("generate [NAME]"));
  EXPECT_THAT(RunGig("generate --help").output, HasSubstr("--seed S"));
}

TEST(Registry, BuiltInPluginsAreExactlyTheExpectedSet) {
  std::set<std::string> names;
  for (const auto& info : BuiltRegistry().List()) names.insert(info.name);
#ifdef GIG_TEST_HAVE_PYTHON_PROVIDER
  EXPECT_EQ(names.erase("python"), 1u);  // the python: plugin provider
#endif
  EXPECT_EQ(names, (std::set<std::string>{"auto", "csdp", "exponential-decay", "jamming-exact",
                                          "mas-connectivity", "mas-operator", "mas-designer", "nash", "sdpa", "subspace",
                                          "stackelberg", "ipopt", "market", "market-firm",
                                          "market-follower", "market-regulator", "jamming-greedy",
                                          "jamming-greedy-iterative", "attack-coalition", "jamming", "gps-spoofing",
                                          "robot-failure", "node-exact", "node-greedy", "mixed-exact",
                                          "random-failures",
                                          "finite", "finite-player", "finite-follower", "finite-leader",
                                          "fictitious-play", "all-equilibria", "lemke-howson", "pure-nash",
                                          "mas", "markets"}));
  EXPECT_TRUE(BuiltRegistry().problems().empty());
}

}  // namespace
}  // namespace gig::testing
