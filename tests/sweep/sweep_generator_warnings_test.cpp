// A sweep over generated networks says what the generator warns of before
// any point runs (stderr and sweep.json's warnings): every solve degenerate
// (checked against the points' own runs: λ₂ under the worst cut is 0 and
// every solve says degenerate) and players frozen under `paper` (every
// player's first solve has no free dimension); an axis that sets what a
// warning is about silences it.
#include <gtest/gtest.h>

#include "gig/game.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

const char* kSweep =
    "generator: {plugin: mas, layers: 3, robots: [3], box: [0, 0, 4, 4], links: 'disk:2', formulation: paper, "
    "max_steps: 1}\nseeds: {from: 1, to: 3}\nset:\n  generator.kconn: [1, 2]\n";

bool Has(const std::vector<std::string>& warnings, const std::string& id, const std::string& text) {
  for (const auto& w : warnings)
    if (w.rfind("point " + id + " ", 0) == 0 && w.find(text) != std::string::npos) return true;
  return false;
}

TEST(SweepGeneratorWarnings, DegenerateAndFrozenNetworksAreSaidAndAgreeWithTheRuns) {
  const std::string dir = TempDir("sweep-generator-warnings");
  WriteText(dir + "/s.yaml", kSweep);
  const CommandResult r = RunGig("sweep " + dir + "/s.yaml -o " + dir + "/out");
  ASSERT_EQ(r.status, 0) << r.output;
  // Said before the first point runs.
  const std::size_t first_warning = r.output.find("gig sweep: warning: point p0000-");
  ASSERT_NE(first_warning, std::string::npos) << r.output;
  EXPECT_LT(first_warning, r.output.find("[1/6]"));
  const Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  ASSERT_TRUE(doc.contains("warnings"));
  const auto warnings = doc["warnings"].get<std::vector<std::string>>();
  int degenerate = 0;
  for (const auto& point : doc["points"]) {
    const std::string id = point["id"];
    SCOPED_TRACE(id);
    const Json run = Json::parse(ReadText(dir + "/out/points/" + id + "/run.json"));
    bool every_solve_degenerate = true, every_player_frozen = true;
    for (const Json& move : run["steps"][1]["moves"]) {
      every_solve_degenerate = every_solve_degenerate && move["details"].contains("degenerate");
      every_player_frozen = every_player_frozen && move["details"]["free_dimensions"] == 0;
    }
    const bool cut_disconnects = run["summary"]["follower_value"].get<double>() < 1e-9;
    EXPECT_EQ(Has(warnings, id, "every solve will be degenerate"), every_solve_degenerate && cut_disconnects);
    EXPECT_EQ(Has(warnings, id, "P1, P2, P3 are frozen"), every_player_frozen);
    EXPECT_TRUE(every_player_frozen);
    degenerate += every_solve_degenerate ? 1 : 0;
  }
  EXPECT_GT(degenerate, 0);
  EXPECT_LT(degenerate, 6);  // kconn: 2 leaves no bridge to cut

  // An axis over anticipates or formulation overrides what the generator wrote.
  WriteText(dir + "/t.yaml", std::string(kSweep) + "  game.players[0].anticipates: [none]\n  game.players[1].formulation: [linearized]\n");
  const CommandResult t = RunGig("sweep " + dir + "/t.yaml -o " + dir + "/out2 -q");
  ASSERT_EQ(t.status, 0) << t.output;
  EXPECT_EQ(t.output.find("generator:"), std::string::npos) << t.output;
  fs::remove_all(dir);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::testing
