// Stackelberg by scenario generation gives the same robust value α as full
// enumeration of the follower's actions, to 1e-6, on the same states: the
// paper's cases at several steps of their runs, and random two-layer
// instances with ψ = 1, 2, 3 (the enumerated problem is the independent truth).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "gig/engine.h"
#include "gig/mas/state.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using mas::AsMas;

// α of player `p`'s robust best response in `doc` at `positions`, with the
// given anticipation mode (a fresh concept object: no warm start).
Response RespondWith(Document doc, int p, const std::string& anticipation,
                     const Eigen::MatrixXd& positions) {
  doc.root["game"]["players"][p]["anticipates"]["anticipation"] = anticipation;
  Composition c = Compose(BuiltRegistry(), doc);
  std::unique_ptr<State> state = c.game->InitialState();
  AsMas(*state).positions() = positions;
  PlayerNode& node = c.players[p];
  return node.subgame->Respond(node, *state, *c.solver);
}

void ExpectSameAlpha(const Document& doc, int p, const Eigen::MatrixXd& x, const std::string& what) {
  const Response all = RespondWith(doc, p, "enumerate", x);
  const Response gen = RespondWith(doc, p, "scenarios", x);
  ASSERT_TRUE(IsUsable(all.solve.status)) << what << ": " << all.solve.solver_message;
  ASSERT_TRUE(IsUsable(gen.solve.status)) << what << ": " << gen.solve.solver_message;
  EXPECT_NEAR(gen.value, all.value, 1e-6) << what;
  // It must not need every action: that would be enumeration with extra steps.
  EXPECT_LT(gen.details["anticipated_actions"].get<int>(),
            all.details["anticipated_actions"].get<int>())
      << what;
}

Eigen::MatrixXd PositionsAt(const Json& step) {
  Eigen::MatrixXd x(step["positions"].size(), 3);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c) x(i, c) = step["positions"][i][c].get<double>();
  return x;
}

class PaperCase : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperCase, ScenarioGenerationMatchesEnumerationAlongTheRun) {
  const std::string file = GetParam();
  const std::string out = TempDir(std::string("scen-") + (file.find('2') != std::string::npos ? "2" : "1"));
  ASSERT_NO_THROW(RunExample("paper/" + file, out));
  std::ifstream in(out + "/run.json");
  const Json run = Json::parse(in);
  const Document doc = LoadDocumentFile(ExamplePath("paper/" + file));
  for (int k : {0, 9, 24, 41, 70})
    for (int p : {0, 1})
      ExpectSameAlpha(doc, p, PositionsAt(run["steps"][k]),
                      file + " step " + std::to_string(k) + " player " + std::to_string(p));
}

INSTANTIATE_TEST_SUITE_P(Cases, PaperCase, ::testing::Values("case1.yaml", "case2.yaml"));

// Two layers, every pair linked, every link attackable, linearized.
std::string RandomInstance(std::mt19937& rng, int uavs, int ugvs, int budget) {
  std::uniform_real_distribution<double> u(0.0, 3.0);
  auto robots = [&](int n) {
    std::vector<std::pair<double, double>> pts;
    while (static_cast<int>(pts.size()) < n) {
      const double a = u(rng), b = u(rng);
      bool ok = true;
      for (auto [p, q] : pts) ok = ok && (p - a) * (p - a) + (q - b) * (q - b) >= 0.36;
      if (ok) pts.emplace_back(a, b);
    }
    std::ostringstream s;
    s << "[";
    for (size_t k = 0; k < pts.size(); ++k) s << (k ? "," : "") << "[" << pts[k].first << "," << pts[k].second << "]";
    return s.str() + "]";
  };
  std::ostringstream c;
  c << "model:\n  game: mas-connectivity\n  weight: {plugin: exponential-decay}\n  layers:\n"
    << "    - {name: uav, altitude: 1.2, min_distance: 0.5, robots: " << robots(uavs) << "}\n"
    << "    - {name: ugv, altitude: 0, min_distance: 0.5, robots: " << robots(ugvs) << "}\n"
    << "  cross_layer: {links: complete, min_distance: 0.5}\n"
    << "game:\n  concept: nash\n  players:\n";
  for (const char* layer : {"uav", "ugv"})
    c << "    - name: P" << layer << "\n      plugin: mas-operator\n      controls: [" << layer
      << "]\n      formulation: linearized\n      anticipates:\n        concept: stackelberg\n"
      << "        follower: {plugin: jamming-exact, budget: " << budget << "}\n";
  return c.str();
}

TEST(ScenarioGeneration, MatchesEnumerationOnRandomInstances) {
  std::mt19937 rng(11);
  struct Size { int budget, uavs, ugvs, trials; };
  for (const Size s : {Size{1, 3, 5, 4}, Size{2, 2, 5, 3}, Size{3, 2, 4, 2}}) {
    for (int t = 0; t < s.trials; ++t) {
      const Document doc = LoadDocumentString(RandomInstance(rng, s.uavs, s.ugvs, s.budget), "<random>");
      Composition c = Compose(BuiltRegistry(), doc);
      const Eigen::MatrixXd x = AsMas(*c.game->InitialState()).positions();
      for (int p : {0, 1})
        ExpectSameAlpha(doc, p, x,
                        "ψ = " + std::to_string(s.budget) + " trial " + std::to_string(t) +
                            " player " + std::to_string(p));
    }
  }
}

}  // namespace
}  // namespace gig::testing
