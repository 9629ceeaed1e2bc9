// The parts of the realised-attack plugins: the seeded offset distribution
// and the max-degree rule, against values computed here.
#include <gtest/gtest.h>

#include <cmath>

#include "gig/config.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "offset_distribution.h"
#include "robot_choice.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

Params OffsetParams(const std::string& yaml) {
  static std::vector<YAML::Node> keep;
  keep.push_back(Validate(YAML::Load(yaml), *OffsetDistribution::ParamSchema(), "events[0].offset",
                          SourceInfo{"test.yaml"}));
  return Params(keep.back(), "events[0].offset", SourceInfo{"test.yaml"});
}

TEST(OffsetDistribution, UniformDrawsStayInBoundsAndRepeatWithTheSeed) {
  OffsetDistribution a(OffsetParams("{lower: [0, -1, 0], upper: [0.2, 1, 0], seed: 7}"));
  OffsetDistribution b(OffsetParams("{lower: [0, -1, 0], upper: [0.2, 1, 0], seed: 7}"));
  const int n = 20000;
  Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::RowVector3d e = a.Draw();
    EXPECT_EQ(e, b.Draw());
    EXPECT_GE(e(0), 0.0);
    EXPECT_LT(e(0), 0.2);
    EXPECT_GE(e(1), -1.0);
    EXPECT_LT(e(1), 1.0);
    EXPECT_EQ(e(2), 0.0);
    sum += e;
  }
  // Mean of U[a, b] is (a + b)/2, standard error (b − a)/√(12 n): 5σ.
  EXPECT_NEAR(sum(0) / n, 0.1, 5 * 0.2 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sum(1) / n, 0.0, 5 * 2.0 / std::sqrt(12.0 * n));
}

TEST(OffsetDistribution, NormalDrawsHaveTheirMeanAndSpread) {
  OffsetDistribution d(OffsetParams("{distribution: normal, mean: [1, 0], stddev: [0.5, 0], seed: 3}"));
  const int n = 20000;
  double sum = 0, sq = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::RowVector3d e = d.Draw();
    EXPECT_EQ(e(1), 0.0);
    sum += e(0);
    sq += (e(0) - 1.0) * (e(0) - 1.0);
  }
  EXPECT_NEAR(sum / n, 1.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sq / n), 0.5, 0.02);
}

TEST(OffsetDistribution, LowerAboveUpperIsAConfigErrorAtItsPath) {
  try {
    OffsetDistribution d(OffsetParams("{lower: [0.3, 0, 0], upper: [0.2, 0, 0]}"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "events[0].offset.lower");
    EXPECT_NE(e.message().find("lower > upper"), std::string::npos) << e.what();
  }
}

// The max-degree rule, checked against degrees summed here from the weights.
TEST(RobotChoice, MaxDegreeIsTheLargestWeightedDegreeAmongTheCandidates) {
  auto model = testing::MakeCase1Model();
  MasGame game(model);
  auto choose = [&](const std::string& yaml, const MasState& s) {
    Schema schema;
    RobotChoice::AddKeys(schema);
    schema.AllowUnknownKeys();
    static std::vector<YAML::Node> keep;
    keep.push_back(Validate(YAML::Load(yaml), schema, "events[0]", SourceInfo{}));
    return RobotChoice(game, Params(keep.back(), "events[0]", SourceInfo{})).Choose(*model, s);
  };
  MasState s(model->initial_positions());
  const testing::PaperWeight f;
  auto best_of = [&](int layer, const std::set<int>& lost) {
    std::vector<double> deg(model->num_robots(), 0.0);
    for (const Link& l : model->links()) {
      if (lost.count(l.i) || lost.count(l.j)) continue;
      const double w = f.Value((s.positions().row(l.i) - s.positions().row(l.j)).squaredNorm());
      deg[l.i] += w;
      deg[l.j] += w;
    }
    int best = -1;
    for (int r = 0; r < model->num_robots(); ++r)
      if (!lost.count(r) && (layer < 0 || model->layer_of(r) == layer) &&
          (best < 0 || deg[r] > deg[best]))
        best = r;
    return best;
  };
  EXPECT_EQ(choose("{robot: max-degree}", s), best_of(-1, {}));
  EXPECT_EQ(choose("{robot: max-degree, layer: uav}", s), best_of(0, {}));
  EXPECT_EQ(choose("{robot: max-degree, layer: ugv}", s), best_of(1, {}));
  const int top = best_of(-1, {});
  s.failed().insert(top);
  EXPECT_EQ(choose("{robot: max-degree}", s), best_of(-1, {top}));
  EXPECT_EQ(choose("{robot: uav.2}", s), 1);
  s.failed() = {0, 1};
  EXPECT_EQ(choose("{robot: max-degree, layer: uav}", s), -1);
}

}  // namespace
}  // namespace gig::mas
