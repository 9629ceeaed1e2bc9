// The paper's case study 3 (§6.A, the comparison with a design that ignores
// attacks): one UAV, six UGVs, a jammer cutting the two most critical
// cross-layer links. Run from the example files. What is checked is what the
// model can support (docs/model.md §6): under the paper's reading of the
// weight, λ₂ obeys the analytic bound that rules out the paper's magnitudes;
// under the distance variant, the secure design keeps more connectivity
// under the worst two cuts than the naive one, pays for it without attack,
// and its UAV stays connected (Boost.Graph components, not a float).
#include <gtest/gtest.h>

#include <cmath>

#include "gig/engine.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/mas/topology.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using namespace gig::mas;

// The example's model, made by its own plugin (to analyse recorded steps).
std::shared_ptr<const Model> ModelOf(const std::string& file) {
  Composition c = Compose(BuiltRegistry(), LoadDocumentFile(ExamplePath(file)));
  return std::dynamic_pointer_cast<MasGame>(c.game)->shared_model();
}

Eigen::MatrixXd PositionsOf(const Json& step) {
  Eigen::MatrixXd x(step["positions"].size(), 3);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c) x(i, c) = step["positions"][i][c].get<double>();
  return x;
}

// The network of `step` after the recorded worst attack.
Topology AttackedTopology(const Model& model, const Json& step) {
  const Eigen::VectorXd w = LinkWeights(model, PositionsOf(step));
  std::vector<bool> cut(model.links().size(), false);
  for (const Json& pair : step["follower_action"]) {
    const int a = model.FindRobot(pair[0]), b = model.FindRobot(pair[1]);
    for (size_t k = 0; k < model.links().size(); ++k) {
      const Link& l = model.links()[k];
      if ((l.i == a && l.j == b) || (l.i == b && l.j == a)) cut[k] = true;
    }
  }
  return AnalyseTopology(model.num_robots(), model.links(), w, cut);
}

TEST(PaperCase3, UnderThePapersReadingLambda2ObeysTheBoundThatRulesOutItsMagnitudes) {
  // Every UAV–UGV squared distance is ≥ 1.2² (the altitude), so each of the
  // UAV's 6 links weighs at most f(1.44) and λ₂ ≤ n/(n−1) · (UAV degree)
  // (Fiedler) ≤ 7/6 · 6 f(1.44) ≈ 0.044 — far below the paper's 0.48.
  const double f144 = std::pow(0.1, (1.0 - 1.44) / (1.0 - 1.2));
  const double bound = 7.0 / 6.0 * 6.0 * f144;
  EXPECT_NEAR(bound, 0.0442, 1e-4);
  for (const char* file : {"paper/case3.yaml", "paper/case3_naive.yaml"}) {
    const RunReport run = RunExample(file);
    for (const Json& step : run.result["steps"]) {
      EXPECT_LE(step["lambda2"].get<double>(), bound) << file << " step " << step["step"];
      EXPECT_LE(step["follower_value"].get<double>(), step["lambda2"].get<double>() + 1e-12);
    }
  }
}

TEST(PaperCase3, UnderTheDistanceVariantTheSecureDesignResistsTheTwoCuts) {
  const RunReport secure = RunExample("paper/case3_distance.yaml");
  const RunReport naive = RunExample("paper/case3_naive_distance.yaml");
  ASSERT_EQ(secure.outcome.solver_failures, 0);
  ASSERT_EQ(naive.outcome.solver_failures, 0);
  const Json& s = secure.result["steps"].back();
  const Json& n = naive.result["steps"].back();
  // Both are assessed by the same attacker: ψ = 2 cross-layer cuts, exact.
  EXPECT_EQ(s["follower_action"].size(), 2u);
  EXPECT_EQ(n["follower_action"].size(), 2u);
  // The secure design keeps more connectivity under its worst attack...
  EXPECT_GT(s["follower_value"].get<double>(), 2.0 * n["follower_value"].get<double>());
  // ... at a price without attack (the paper's "price of security").
  EXPECT_LT(s["lambda2"].get<double>(), n["lambda2"].get<double>());
  // After the worst two cuts the secure network, UAV included, is one
  // component; so is the naive one here, since no weight is ever 0.
  const auto model = ModelOf("paper/case3_distance.yaml");
  EXPECT_TRUE(AttackedTopology(*model, s).connected());
  EXPECT_TRUE(AttackedTopology(*model, n).connected());
}

}  // namespace
}  // namespace gig::testing
