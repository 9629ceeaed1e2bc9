// `gig explore`: perturbed starts, distances modulo the plane's rigid
// motions, and the clustering of final states. The distance is checked
// against a brute-force search over rotations, and the symmetry claim itself
// against runs from a mirrored and a rotated start.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gig/engine.h"
#include "gig/explore.h"
#include "gig/exploration.h"
#include "gig/mas/mas_game.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

Composition Case1(const std::vector<std::string>& overrides = {}) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  for (const auto& o : overrides) ApplyOverride(doc, o);
  return Compose(BuiltRegistry(), doc);
}

const Exploration& ExplorationOf(const Composition& c) {
  return dynamic_cast<const Exploration&>(*c.game);
}

Json Step(const std::vector<std::array<double, 2>>& xy) {
  Json positions = Json::array();
  for (const auto& p : xy) positions.push_back({p[0], p[1], 0.0});
  return {{"positions", positions}};
}

// min over rotations θ (a grid) and reflection of the least-squares fit, then
// the largest deviation at that fit: the definition, by brute force.
double BruteForceDistance(const std::vector<std::array<double, 2>>& a,
                          const std::vector<std::array<double, 2>>& b) {
  auto centred = [](std::vector<std::array<double, 2>> p) {
    double cx = 0, cy = 0;
    for (auto& q : p) cx += q[0], cy += q[1];
    cx /= p.size(), cy /= p.size();
    for (auto& q : p) q[0] -= cx, q[1] -= cy;
    return p;
  };
  const auto ca = centred(a), cb = centred(b);
  double best_sq = INFINITY, best_max = 0;
  for (int reflect = 0; reflect < 2; ++reflect)
    for (int k = 0; k < 200000; ++k) {
      const double t = 2 * M_PI * k / 200000, c = std::cos(t), s = std::sin(t);
      double sq = 0, mx = 0;
      for (size_t i = 0; i < ca.size(); ++i) {
        const double x = ca[i][0], y = reflect ? -ca[i][1] : ca[i][1];
        const double dx = c * x - s * y - cb[i][0], dy = s * x + c * y - cb[i][1];
        sq += dx * dx + dy * dy;
        mx = std::max(mx, std::hypot(dx, dy));
      }
      if (sq < best_sq) best_sq = sq, best_max = mx;
    }
  return best_max;
}

TEST(Exploration, RigidMotionsOfThePlaneAreNoDistance) {
  const Composition c = Case1();
  const std::vector<std::array<double, 2>> a{{0, 0}, {2, 0}, {0, 1}, {3, 4}};
  std::vector<std::array<double, 2>> moved;
  const double t = 0.7;
  for (const auto& p : a)  // reflect in the x axis, rotate by t, translate
    moved.push_back({std::cos(t) * p[0] + std::sin(t) * p[1] + 5,
                     std::sin(t) * p[0] - std::cos(t) * p[1] - 2});
  EXPECT_LT(ExplorationOf(c).DistanceModuloSymmetry(Step(a), Step(moved)), 1e-12);
}

TEST(Exploration, TheDistanceOfTwoShapesIsTheBruteForceOne) {
  const Composition c = Case1();
  const std::vector<std::array<double, 2>> a{{0, 0}, {2, 0}, {0, 1}, {3, 4}};
  const std::vector<std::array<double, 2>> b{{0.1, 0}, {2, 0.3}, {-0.2, 1}, {3, 3.5}};
  EXPECT_NEAR(ExplorationOf(c).DistanceModuloSymmetry(Step(a), Step(b)), BruteForceDistance(a, b), 1e-4);
}

TEST(Exploration, PerturbedStartsAreSeededBoundedAndKeepTheMinimumDistances) {
  const Composition c = Case1();
  const auto* game = dynamic_cast<const mas::MasGame*>(c.game.get());
  const mas::Model& model = game->model();
  const Json& section = c.config["model"];
  const Json a = ExplorationOf(c).PerturbedModel(section, 7, 0.4);
  EXPECT_EQ(a, ExplorationOf(c).PerturbedModel(section, 7, 0.4));
  EXPECT_NE(a, ExplorationOf(c).PerturbedModel(section, 8, 0.4));
  // The perturbed config's own start: every robot within 0.4, every minimum
  // distance the original start kept still kept.
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  doc.root["model"] = FromJson(a);
  const Composition moved = Compose(BuiltRegistry(), doc);
  const Eigen::MatrixXd& x0 = model.initial_positions();
  const Eigen::MatrixXd& x1 = dynamic_cast<const mas::MasGame&>(*moved.game).model().initial_positions();
  for (int i = 0; i < model.num_robots(); ++i) {
    EXPECT_LE((x1.row(i) - x0.row(i)).norm(), 0.4 + 1e-12) << i;
    EXPECT_GT((x1.row(i) - x0.row(i)).norm(), 0) << i;
    for (int j = i + 1; j < model.num_robots(); ++j)
      if ((x0.row(i) - x0.row(j)).norm() >= model.MinDistance(i, j))
        EXPECT_GE((x1.row(i) - x1.row(j)).norm(), model.MinDistance(i, j)) << i << " " << j;
  }
}

TEST(Exploration, AMirroredOrRotatedStartEndsAtTheSameEquilibrium) {
  // The claim the clustering rests on: the dynamics commutes with the
  // plane's rigid motions, so runs from a mirrored or rotated start end at
  // the mirrored or rotated state (to the solver's tolerance).
  const std::vector<std::string> shorter{"game.schedule.max_steps=12"};
  Document base = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(base, shorter[0]);
  const Json start = RunDocument(BuiltRegistry(), base, {}).result;
  const Composition c = Compose(BuiltRegistry(), base);
  for (const char* motion : {"mirror", "rotate"}) {
    Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
    ApplyOverride(doc, shorter[0]);
    for (YAML::Node layer : doc.root["model"]["layers"])
      for (YAML::Node robot : layer["robots"]) {
        const double x = robot[0].as<double>(), y = robot[1].as<double>();
        const bool mirror = std::string(motion) == "mirror";
        robot[0] = mirror ? -x : -y;
        robot[1] = mirror ? y : x;
      }
    const Json moved = RunDocument(BuiltRegistry(), doc, {}).result;
    // The solver's answers to the mirrored programs differ in their last
    // digits, and 12 steps add that up (1.5e-6 of λ₂ measured): explore's
    // default tolerances must still count both runs as one equilibrium.
    const ExploreOptions defaults;
    EXPECT_LE(ExplorationOf(c).DistanceModuloSymmetry(start["steps"].back(), moved["steps"].back()),
              defaults.distance_tolerance)
        << motion;
    EXPECT_LE(std::abs(start["summary"]["lambda2"].get<double>() - moved["summary"]["lambda2"].get<double>()),
              defaults.value_tolerance)
        << motion;
    // And the symmetry is real, not a tolerance: a different start is far.
    EXPECT_GT(ExplorationOf(c).DistanceModuloSymmetry(start["steps"].front(), start["steps"].back()),
              100 * defaults.distance_tolerance);
  }
}

TEST(Explore, StartsThatDoNotMoveAreOneEquilibrium) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=6");
  ExploreOptions options;
  options.starts = 3;
  options.scale = 0;
  const ExploreReport report = RunExplore(BuiltRegistry(), doc, options);
  ASSERT_EQ(report.result["equilibria"].size(), 1u) << report.result.dump(1);
  EXPECT_EQ(report.result["equilibria"][0]["basin"], 4);
}

TEST(Explore, MembersMatchTheirRepresentativeAndRepresentativesDiffer) {
  const std::string dir = TempDir("explore");
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=10");
  ExploreOptions options;
  options.starts = 4;
  options.seed = 11;
  options.scale = 0.3;
  options.output_dir = dir;
  const ExploreReport report = RunExplore(BuiltRegistry(), doc, options);
  const Json& result = report.result;
  const Composition c = Compose(BuiltRegistry(), doc);
  auto final_step = [&](const Json& start) {
    std::ifstream in(dir + "/" + start["run"].get<std::string>());
    return Json::parse(in)["steps"].back();
  };
  int members = 0;
  for (const Json& e : result["equilibria"]) {
    const Json rep = final_step(result["starts"][e["representative"].get<size_t>()]);
    for (const Json& m : e["members"]) {
      const Json& start = result["starts"][m.get<size_t>()];
      EXPECT_EQ(start["cluster"], e["id"]);
      EXPECT_LE(ExplorationOf(c).DistanceModuloSymmetry(rep, final_step(start)), options.distance_tolerance);
      ++members;
    }
    for (const Json& other : result["equilibria"]) {
      if (other["id"].get<int>() <= e["id"].get<int>()) continue;
      const Json rep2 = final_step(result["starts"][other["representative"].get<size_t>()]);
      const bool far = ExplorationOf(c).DistanceModuloSymmetry(rep, rep2) > options.distance_tolerance;
      const bool other_value =
          std::abs(e["value"].get<double>() - other["value"].get<double>()) > options.value_tolerance;
      EXPECT_TRUE(far || other_value) << e["id"] << " and " << other["id"];
    }
  }
  EXPECT_EQ(members, 5);
  std::ifstream in(dir + "/explore.json");
  EXPECT_EQ(Json::parse(in), result);
  std::filesystem::remove_all(dir);
}

TEST(Explore, AGameWithoutExplorationIsRefusedBeforeAnyRun) {
  Document doc = LoadDocumentFile(ExamplePath("markets/cournot.yaml"));
  try {
    RunExplore(BuiltRegistry(), doc, {});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "model.game");
  }
}

TEST(Explore, AStartThatCannotMoveSaysSoBeforeAnyRun) {
  // ugv.1 sits at the centre of a regular pentagon of UGVs, each exactly its
  // minimum distance 1.5 away (plus 1e-9): any move of up to 2.4 brings it
  // closer to one of them, so no perturbed start exists.
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "model.layers[1].min_distance=1.5");
  ApplyOverride(doc,
                "model.layers[1].robots=[[0, 0], [1.500000001, 0.0], [0.4635254919, 1.4265847754], "
                "[-1.2135254924, 0.881677879], [-1.2135254924, -0.881677879], "
                "[0.4635254919, -1.4265847754]]");
  ExploreOptions options;
  options.starts = 2;
  options.scale = 0.5;
  options.output_dir = TempDir("explore-stuck") + "/out";
  try {
    RunExplore(BuiltRegistry(), doc, options);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "--scale") << e.what();
    EXPECT_NE(e.message().find("ugv.1"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(options.output_dir));
}

TEST(ExploreCli, BadOptionsAreExit2) {
  const CommandResult r = RunGig("explore " + ExamplePath("paper/case1.yaml") + " --scale -1 -o /tmp/x");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--scale"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gig::testing
