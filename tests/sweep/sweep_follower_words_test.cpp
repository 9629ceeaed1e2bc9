// sweep.json's follower_words and the y label of follower_value figures: in
// the assessed follower's words, made from what it declares and its config
// (links or robots, ψ, targets, exact or not), or its own (random-failures
// offers gig::FollowerOutcomeWords), and absent when the points' followers
// say different things.
#include <gtest/gtest.h>

#include "gig/game.h"
#include "sweep_test_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

std::string WordsOf(const std::string& assess, const std::string& name) {
  const std::string dir = TempDir("sweep-follower-words-" + name);
  WriteText(dir + "/s.yaml",
            "generator: {plugin: mas, layers: 2, robots: [3], box: [0, 0, 3, 3], links: complete, players: team, "
            "budget: 0, max_steps: 1}\nseeds: {from: 1, to: 2}\nset:\n  assess: " + assess + "\n");
  const CommandResult r = RunGig("sweep " + dir + "/s.yaml -o " + dir + "/out -q");
  EXPECT_EQ(r.status, 0) << r.output;
  const Json doc = Json::parse(ReadText(dir + "/out/sweep.json"));
  std::filesystem::remove_all(dir);
  return doc.value("follower_words", std::string("(none)"));
}

TEST(SweepFollowerWords, TheAssessedFollowersWordsWithPsiFromItsConfig) {
  EXPECT_EQ(WordsOf("[{plugin: jamming-exact, budget: 2}]", "exact"), "under the worst 2-link attack");
  EXPECT_EQ(WordsOf("[{plugin: jamming-exact, budget: 1, targets: cross-layer}]", "cross"),
            "under the worst 1-link cross-layer attack");
  EXPECT_EQ(WordsOf("[{plugin: jamming-greedy, budget: 1}]", "greedy"), "under the 1-link attack of jamming-greedy");
  EXPECT_EQ(WordsOf("[{plugin: node-exact, budget: 2}]", "node"), "after the worst loss of 2 robots");
  // Its own words (gig::FollowerOutcomeWords), its measure and p in them.
  EXPECT_EQ(WordsOf("[{plugin: random-failures, p: 0.1}]", "random"), "expected under random link failures (p = 0.1)");
  EXPECT_EQ(WordsOf("[{plugin: random-failures, p: 0.2, of: robots, measure: cvar, alpha: 0.1}]", "cvar"),
            "as the mean of its worst 10 % (CVaR) under random robot failures (p = 0.2)");
  // Two followers with different words: none (the game's own words are used).
  EXPECT_EQ(WordsOf("[{plugin: jamming-exact, budget: 1}, {plugin: jamming-exact, budget: 2}]", "two"), "(none)");
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::testing
