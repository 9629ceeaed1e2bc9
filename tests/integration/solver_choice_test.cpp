// Case 1 (examples/paper/case1.yaml) run with each SDP solver plugin as
// `--set solver.plugin=<name>` does: every solver gives the trajectory CSDP
// gives (λ₂ at every step and the final λ₂ to 1e-5, the same worst attacks),
// and run.json records the solver used. Both players anticipate by
// enumeration, so every solver gets the same programs: under scenario
// generation two solvers may settle on different (equally valid) working sets
// where attacks nearly tie (case 1's ugv.1–ugv.3 and ugv.4–ugv.6), and the
// trajectories then part by more than solver accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

RunReport RunCase1With(const std::string& solver) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "solver.plugin=" + solver);
  for (int p : {0, 1})
    ApplyOverride(doc, "game.players[" + std::to_string(p) + "].anticipates.anticipation=enumerate");
  return RunDocument(BuiltRegistry(), doc, RunOptions{});
}

class Case1Solvers : public ::testing::TestWithParam<std::string> {
 protected:
  static const RunReport& Csdp() {
    static const RunReport* report = new RunReport(RunCase1With("csdp"));
    return *report;
  }
};

TEST_P(Case1Solvers, TrajectoryAndFinalLambda2MatchCsdp) {
  const RunReport& reference = Csdp();
  const RunReport other = RunCase1With(GetParam());
  EXPECT_EQ(other.result["config"]["solver"]["plugin"], GetParam());
  EXPECT_EQ(other.result["summary"]["solver_failures"], 0);
  const Json& a = reference.result["steps"];
  const Json& b = other.result["steps"];
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i]["lambda2"].get<double>(), b[i]["lambda2"].get<double>(), 1e-5) << "step " << i;
    EXPECT_EQ(a[i]["follower_action"], b[i]["follower_action"]) << "step " << i;
  }
  EXPECT_NEAR(reference.result["summary"]["lambda2"].get<double>(),
              other.result["summary"]["lambda2"].get<double>(), 1e-5);
  EXPECT_NEAR(reference.result["summary"]["follower_value"].get<double>(),
              other.result["summary"]["follower_value"].get<double>(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Case1, Case1Solvers, ::testing::Values("sdpa", "auto"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace gig::testing
