// The hardening design (examples/games_in_games/hardening.yaml, model.md §16):
// a designer chooses which one of case 1's 19 attackable links to protect,
// leading the operators' Nash game. Its choice and its value must be the
// best of 19 separate runs of case 1, each with that link added to
// model.protected_links and assessed by jamming-exact (their final
// follower_value): what protecting the link means, computed without any
// designer. Config errors of the designer name their key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gig/error.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

// The final follower_value of case 1 with `link` protected as well.
double SeparateRun(const Json& link) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "model.protected_links=[[ugv.3, ugv.4], [" + link[0].get<std::string>() +
                         ", " + link[1].get<std::string>() + "]]");
  const RunReport r = RunDocument(BuiltRegistry(), doc, RunOptions{});
  EXPECT_EQ(r.result["summary"]["solver_failures"], 0) << link.dump();
  return r.result["steps"].back()["follower_value"].get<double>();
}

TEST(Hardening, TheDesignersLinkAndValueAreTheBestOfTheSeparateRuns) {
  const RunReport tree = RunExample("games_in_games/hardening.yaml");
  ASSERT_EQ(tree.result["summary"]["solver_failures"], 0) << tree.result["summary"].dump();
  const Json& step = tree.result["steps"].back();
  ASSERT_EQ(step["step"], 1);
  const Json& move = step["moves"][0];
  ASSERT_EQ(move["player"], "designer");
  const Json& subgame = move["details"]["subgame"];

  // The candidates, in the designer's order: the links the model does not
  // protect, in the model's link order.
  std::vector<Json> candidates;
  for (const Json& l : tree.result["model"]["links"])
    if (!l["protected"].get<bool>()) candidates.push_back(l["robots"]);
  ASSERT_EQ(candidates.size(), 19u);
  ASSERT_EQ(subgame["candidates"], 19);

  // The best separate run; ties (within the leader's tolerance, 1e-7
  // relative) go to the first, as the designer's do.
  std::vector<double> separate;
  for (const Json& link : candidates) separate.push_back(SeparateRun(link));
  std::size_t best = 0;
  for (std::size_t i = 1; i < separate.size(); ++i)
    if (separate[i] > separate[best] + 1e-7 * std::max(1.0, std::abs(separate[best]))) best = i;

  EXPECT_EQ(subgame["chosen"].get<std::size_t>(), best);
  EXPECT_EQ(subgame["decision"], Json({{"protect", Json::array({candidates[best]})}}));
  EXPECT_EQ(step["hardened"], Json::array({candidates[best]}));
  // The operators' game after the decision is case 1 with that link
  // protected; its plays inside the tree start from the objects' warm starts
  // (the previous candidate's binding attacks), which change the solver's
  // path, not the game: the same value to the operators' own tolerance.
  const double value = subgame["value"].get<double>();
  EXPECT_NEAR(value, separate[best], 1e-6 * std::max(1.0, std::abs(separate[best])));
  // The run's assessment of its final state is the designer's value of it.
  EXPECT_EQ(step["follower_value"].get<double>(), value);
  EXPECT_EQ(move["value"].get<double>(), value);
}

Document Designer(const std::string& keys) {
  Document doc = LoadDocumentFile(ExamplePath("games_in_games/hardening.yaml"));
  for (std::size_t at = 0; at < keys.size();) {
    const std::size_t end = std::min(keys.find(';', at), keys.size());
    ApplyOverride(doc, keys.substr(at, end - at));
    at = end + 1;
  }
  return doc;
}

void ExpectConfigError(const Document& doc, const std::string& path, const std::string& says) {
  try {
    RunDocument(BuiltRegistry(), doc, RunOptions{});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(says));
  }
}

TEST(Hardening, TheDesignersKeysAreCheckedAtTheirPaths) {
  const std::string at = "game.players[0].";
  ExpectConfigError(Designer(at + "protect=20"), at + "protect", "≤ 19");
  ExpectConfigError(Designer(at + "protect=0"), at + "protect", "≥ 1");
  ExpectConfigError(Designer(at + "links=[[ugv.3, ugv.4]]"), at + "links[0]", "already protected");
  ExpectConfigError(Designer(at + "links=[[ugv.1, ugv.6]]"), at + "links[0]", "no link between");
  ExpectConfigError(Designer(at + "links=[[ugv.1, ugv.2], [ugv.2, ugv.1]]"), at + "links[1]",
                    "listed twice");
  ExpectConfigError(Designer(at + "links=[[ugv.1, ugv.2]];" + at + "protect=2"), at + "protect",
                    "≤ 1");
  ExpectConfigError(Designer(at + "assess.budget=40"), at + "assess.budget", "≤ 19");
}

}  // namespace
}  // namespace gig::testing
