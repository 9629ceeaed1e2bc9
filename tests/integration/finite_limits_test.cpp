// The finite family's limits, through the gig program: a game too large for
// the memory limit is refused at composition (exit 2, the key path, nothing
// written) before its tables or a concept's working set are built; the
// enumeration takes any number of actions; run.json records a large game's
// tables by their digest, and gig plot and --resume still work on it; and a run's convergence does not depend on the payoffs' scale.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "gig/finite/equilibrium_enumeration.h"
#include "gig/finite/game_generators.h"
#include "gig/fnv1a.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

Json ReadRun(const std::string& out) {
  std::ifstream in(out + "/run.json");
  return Json::parse(in);
}

// `gig run` of a generated m × n game under `concept` (and its players).
std::string Generated(const std::string& kind, int m, int n, const std::string& game) {
  return "model:\n  game: finite\n  generate: {kind: " + kind + ", actions: [" +
         std::to_string(m) + ", " + std::to_string(n) + "]}\ngame:\n" + game;
}

const char* kLemkeHowson =
    "  concept: lemke-howson\n  labels: [0]\n"
    "  players: [{name: row, plugin: finite-player}, {name: col, plugin: finite-player}]\n";

struct Refusal {
  std::string what, config;
  double limit_mib;  // with gig itself holding 15 MiB
  std::string at, message;
  int line;
};

// What gig itself holds when the engine checks memory (the plan's "already
// held by gig and its plugins"), in MiB: about 15 in a release build, several
// times that under AddressSanitizer, whose shadow memory counts too. Read
// from a refusal under a limit of one byte.
double HeldByGigMiB(const std::string& config) {
  const CommandResult r = RunGig("run " + config + " -q -o /nonexistent/never --max-memory 1", "GIG_PLUGIN_PATH=");
  const std::string key = " already held by gig";
  const std::size_t end = r.output.find(key);
  // The parts are listed largest first, "(A for ...; B already held ...":
  // this one starts after the last "(" or ";" before it.
  const std::size_t start = end == std::string::npos ? end : r.output.find_last_of("(;", end);
  if (end == std::string::npos || start == std::string::npos) {
    ADD_FAILURE() << "no 'already held' part in: " << r.output;
    return 15.0;
  }
  std::istringstream in(r.output.substr(start + 1, end - start - 1));
  double value = 0.0;
  std::string unit;
  in >> value >> unit;
  const double scale = unit == "GiB" ? 1024.0 : unit == "KiB" ? 1.0 / 1024 : unit == "B" ? 1.0 / (1 << 20) : 1.0;
  return value * scale;
}

// Each is exit 2 under --max-memory, naming the file, line and key, the part
// that does not fit, and writes nothing. The limits leave room for gig
// itself (about 15 MiB in a release build; a sanitized gig holds more, and
// the limits rise by the difference) and for what each case builds before it
// is refused.
TEST(FiniteLimits, TooLargeForTheMemoryLimitIsRefusedAtComposition) {
  const std::string dir = TempDir("finite-memory");
  const std::string leader =
      "  concept: nash\n  players:\n    - name: row\n      plugin: finite-player\n"
      "      anticipates: {concept: stackelberg, follower: {plugin: finite-follower, player: col}}\n";
  const std::vector<Refusal> cases{
      // 2 tables of 16.8M profiles, 256 MiB: refused before they are drawn.
      {"the tables", Generated("random", 4096, 4096, kLemkeHowson), 100, "model.generate.actions",
       "256.0 MiB for the payoff tables (2 of 1.68e+07 profiles)", 3},
      // Tables of 16 MiB fit; Lemke–Howson's tableaux (32 MiB) do not.
      {"Lemke–Howson", Generated("coordination", 1024, 1024, kLemkeHowson), 60, "game.concept",
       "32.0 MiB for its two tableaux of 2049 columns", 5},
      // 2 × 2000 (1M vertices of Q, each of 2000 coordinates): tens of GiB.
      {"all-equilibria", Generated("random", 2, 2000,
                                   "  concept: all-equilibria\n  players: [{name: row, plugin: "
                                   "finite-player}]\n"),
       1024, "game.concept", "for the vertices of the best-response polytopes", 5},
      // The commitment LPs of a 1500 × 1500 game: hundreds of MiB.
      {"a leader's LPs", Generated("random", 1500, 1500, leader), 200, "model",
       "for a commitment LP of 1500 variables and 2999 inequalities", 2},
  };
  const double extra = std::max(0.0, HeldByGigMiB(Write(dir, "probe.yaml", cases[0].config)) - 15.0);
  for (const Refusal& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string config = Write(dir, "game.yaml", c.config);
    const std::string out = dir + "/out";
    const std::string limit = std::to_string(static_cast<long>(std::ceil(c.limit_mib + extra))) + "M";
    const CommandResult r =
        RunGig("run " + config + " -q -o " + out + " --max-memory " + limit, "GIG_PLUGIN_PATH=");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(config + ":" + std::to_string(c.line) + ": " + c.at + ": "));
    EXPECT_THAT(r.output, HasSubstr(c.message));
    EXPECT_THAT(r.output, HasSubstr("(--max-memory " + limit + "): make the model smaller"));
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// More than 64 actions in all (the enumeration once kept labels in 64 bits):
// a 2 × 70 game's equilibria are found, the same as the library finds.
TEST(FiniteLimits, AllEquilibriaTakesMoreThanSixtyFourActions) {
  const std::string dir = TempDir("finite-many-actions");
  const std::string config = Write(
      dir, "game.yaml",
      Generated("random", 2, 70,
                "  concept: all-equilibria\n  players: [{name: row, plugin: finite-player}, "
                "{name: col, plugin: finite-player}]\n"));
  const CommandResult r = RunGig("run " + config + " -q -o " + dir + "/out", "GIG_PLUGIN_PATH=");
  ASSERT_EQ(r.status, 0) << r.output;
  const Json run = ReadRun(dir + "/out");
  EXPECT_EQ(run["status"], "converged");
  const finite::NormalFormGame game = finite::RandomIntegerGame({2, 70}, 1, 9, 1);
  const std::size_t expected =
      finite::EnumerateExtremeEquilibria(game.RowPayoffs(), game.ColumnPayoffs()).size();
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(run["steps"][1]["moves"][0]["details"]["equilibria_found"], expected);
}

// A 101 × 100 game (20200 payoffs, above 10000): run.json's model holds each
// table's FNV-1a digest (of its doubles' bytes, computed here from the same
// generator) and the config key the tables come from, not the tables; gig
// plot reads the run and --resume continues it (both read `config`, not
// `model`, for the game; gig verify does not take finite games).
TEST(FiniteLimits, ALargeGamesTablesAreRecordedByTheirDigest) {
  const std::string dir = TempDir("finite-digest");
  const std::string config = Write(
      dir, "game.yaml",
      Generated("zero-sum", 101, 100,
                "  concept: nash\n  schedule: {max_steps: 2}\n  players: [{name: row, plugin: "
                "finite-player}, {name: col, plugin: finite-player}]\n"));
  const std::string out = dir + "/out";
  CommandResult r = RunGig("run " + config + " -q -o " + out, "GIG_PLUGIN_PATH=");
  ASSERT_EQ(r.status, 0) << r.output;
  Json run = ReadRun(out);
  ASSERT_EQ(run["status"], "step-limit") << "the resume below needs an unfinished run";
  const Json model = run["model"];
  EXPECT_FALSE(model.contains("payoffs"));
  ASSERT_TRUE(model.contains("payoff_tables")) << model.dump().substr(0, 300);
  EXPECT_EQ(model["payoff_tables"]["entries"], 20200);
  EXPECT_EQ(model["payoff_tables"]["source"], "config.model.generate");
  const finite::NormalFormGame game = finite::RandomZeroSumGame({101, 100}, 1, 9, 1);
  for (int p = 0; p < 2; ++p) {
    const std::vector<double>& t = game.payoff_table(p);
    EXPECT_EQ(model["payoff_tables"]["fnv1a64"][p == 0 ? "row" : "col"],
              Fnv1a64Hex(std::string_view(reinterpret_cast<const char*>(t.data()),
                                          t.size() * sizeof(double))));
  }
  EXPECT_EQ(model["players"][1]["actions"].size(), 100u);
  EXPECT_LT(std::filesystem::file_size(out + "/run.json"), 200000u);

  r = RunGig("plot " + out + "/run.json --figures value -o " + dir + "/figures", "GIG_PLUGIN_PATH=");
  EXPECT_EQ(r.status, 0) << r.output;
  r = RunGig("run --resume " + out + " --set game.schedule.max_steps=3 -q", "GIG_PLUGIN_PATH=");
  EXPECT_EQ(r.status, 0) << r.output;
  run = ReadRun(out);
  EXPECT_EQ(run["steps"].size(), 4u);
  EXPECT_EQ(run["model"]["payoff_tables"], model["payoff_tables"]);
}

// Convergence is relative to the payoffs' scale: matching pennies × 1e-12
// has one equilibrium (½, ½), not its four pure profiles (whose NashConv,
// 2e-12, is below any absolute tolerance), and a 3 × 3 game of payoffs near
// 1e12 converges at its Lemke–Howson end point (NashConv there, 5e-4, is the
// rounding of such payoffs: 5e-16 of their range).
TEST(FiniteLimits, ConvergenceDoesNotDependOnThePayoffsScale) {
  const std::string dir = TempDir("finite-scale");
  const std::string players =
      "  players: [{name: row, plugin: finite-player}, {name: col, plugin: finite-player}]\n";
  const std::string pennies =
      "model:\n  game: finite\n  players:\n    - {name: row, actions: [H, T]}\n"
      "    - {name: col, actions: [H, T]}\n  payoffs:\n    row: [[1e-12, -1e-12], [-1e-12, 1e-12]]\n"
      "    col: [[-1e-12, 1e-12], [1e-12, -1e-12]]\ngame:\n  concept: all-equilibria\n" + players;
  CommandResult r = RunGig("run " + Write(dir, "pennies.yaml", pennies) + " -q -o " + dir + "/a",
                           "GIG_PLUGIN_PATH=");
  ASSERT_EQ(r.status, 0) << r.output;
  Json run = ReadRun(dir + "/a");
  EXPECT_EQ(run["status"], "converged");
  ASSERT_EQ(run["steps"][1]["moves"][0]["details"]["equilibria_found"], 1);
  EXPECT_EQ(run["steps"][1]["profile"]["row"]["H"], 0.5);

  // A zero-sum game of one fully mixed equilibrium, payoffs up to 6e12.
  const std::string large =
      "model:\n  game: finite\n  players:\n    - {name: row, actions: [a, b, c]}\n"
      "    - {name: col, actions: [x, y, z]}\n  payoffs:\n"
      "    row: [[0, -2e12, 3e12], [1e12, 0, -4e12], [-5e12, 6e12, 0]]\n"
      "    col: [[0, 2e12, -3e12], [-1e12, 0, 4e12], [5e12, -6e12, 0]]\n"
      "game:\n  concept: lemke-howson\n" + players;
  r = RunGig("run " + Write(dir, "large.yaml", large) + " -q -o " + dir + "/b", "GIG_PLUGIN_PATH=");
  ASSERT_EQ(r.status, 0) << r.output;
  run = ReadRun(dir + "/b");
  EXPECT_EQ(run["status"], "converged") << run["steps"][1]["nash_conv"];
  EXPECT_GT(run["steps"][1]["profile"]["row"]["c"].get<double>(), 0.1);  // mixed
  EXPECT_LE(run["steps"][1]["nash_conv"].get<double>(), 1e-9 * 22e12);
}

}  // namespace
}  // namespace gig::testing
