// The step safeguard with the `paper` formulation: the paper's case 1 run
// with `safeguard: true`. Without it the run cycles from about step 40
// (docs/model.md §7) and its robust λ₂ dips by ~1e-4 several times; with it
// λ₂ under the exact worst cut never decreases, and the cycle is broken.
#include <gtest/gtest.h>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

Json RunCase1(bool safeguard) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, std::string("game.schedule.safeguard=") + (safeguard ? "true" : "false"));
  return RunDocument(BuiltRegistry(), doc, {}).result;
}

int Decreases(const Json& result) {
  int n = 0;
  const Json& steps = result["steps"];
  for (std::size_t k = 1; k < steps.size(); ++k)
    n += steps[k]["follower_value"].get<double>() < steps[k - 1]["follower_value"].get<double>();
  return n;
}

TEST(SafeguardPaperCase1, RobustLambda2NeverDecreasesAndTheRunComesToRest) {
  const Json guarded = RunCase1(true);
  EXPECT_EQ(Decreases(guarded), 0);
  EXPECT_EQ(guarded["status"], "converged");
  EXPECT_GT(guarded["summary"]["safeguard"]["shrunk"].get<int>(), 0);
  // The same run without it: the dips the safeguard removes are real.
  const Json plain = RunCase1(false);
  EXPECT_GT(Decreases(plain), 0);
  EXPECT_FALSE(plain["summary"].contains("safeguard"));
}

}  // namespace
}  // namespace gig::testing
