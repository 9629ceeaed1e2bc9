// random-failures in a run (examples/attacks/random_failures.yaml): the
// expected λ₂, CVaR and quantile recorded at every step equal an own
// enumeration of the 64 failure patterns of the six UAV–UGV links over the
// recorded link weights (own Laplacian and λ₂, the measures by their
// definitions); the quantile's action leaves its value; its keys' errors
// name their path. Anticipated (examples/attacks/random_failures_anticipated
// .yaml): through its reaction only, one attack block per pattern, the same
// enumeration recorded; measure: quantile refused at its key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "gig/engine.h"
#include "gig/error.h"
#include "gig/memory_estimate.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

struct Pattern {
  double lambda2 = 0.0, probability = 0.0;
};

// λ₂ of the recorded network without the links `cut`.
double Lambda2Without(const Json& run, const Json& weights, const std::vector<int>& cut) {
  const Json& links = run["model"]["links"];
  std::map<std::string, int> index;
  int count = 0;
  for (const auto& id : run["model"]["robots"]) index[id.get<std::string>()] = count++;
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(count, count);
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    const int a = index.at(links[k]["robots"][0]), b = index.at(links[k]["robots"][1]);
    const double w = weights[k];
    l(a, a) += w, l(b, b) += w, l(a, b) -= w, l(b, a) -= w;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(l, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

std::vector<Pattern> Patterns(const Json& run, const Json& step, double p) {
  std::vector<int> cross;
  const Json& links = run["model"]["links"];
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k]["kind"] == "cross-layer" && !links[k]["protected"].get<bool>())
      cross.push_back(static_cast<int>(k));
  EXPECT_EQ(cross.size(), 6u);
  std::vector<Pattern> out;
  for (int mask = 0; mask < 64; ++mask) {
    std::vector<int> cut;
    double probability = 1.0;
    for (int i = 0; i < 6; ++i) {
      const bool fails = (mask >> i) & 1;
      probability *= fails ? p : 1 - p;
      if (fails) cut.push_back(cross[static_cast<std::size_t>(i)]);
    }
    out.push_back({Lambda2Without(run, step["weights"], cut), probability});
  }
  return out;
}

double Expected(const std::vector<Pattern>& o) {
  double s = 0.0;
  for (const Pattern& x : o) s += x.probability * x.lambda2;
  return s;
}
double Quantile(const std::vector<Pattern>& o, double alpha) {  // inf {x : F(x) ≥ α}
  double best = INFINITY;
  for (const Pattern& c : o) {
    double f = 0.0;
    for (const Pattern& x : o) f += x.lambda2 <= c.lambda2 ? x.probability : 0.0;
    if (f >= alpha) best = std::min(best, c.lambda2);
  }
  return best;
}
double Cvar(const std::vector<Pattern>& o, double alpha) {  // max_t t − E[(t − X)₊]/α
  double best = -INFINITY;
  for (const Pattern& c : o) {
    double shortfall = 0.0;
    for (const Pattern& x : o) shortfall += x.probability * std::max(c.lambda2 - x.lambda2, 0.0);
    best = std::max(best, c.lambda2 - shortfall / alpha);
  }
  return best;
}

std::vector<int> LinksOf(const Json& run, const Json& action) {
  std::vector<int> out;
  const Json& links = run["model"]["links"];
  for (const Json& pair : action)
    for (std::size_t k = 0; k < links.size(); ++k) {
      const Json& r = links[k]["robots"];
      if ((r[0] == pair[0] && r[1] == pair[1]) || (r[0] == pair[1] && r[1] == pair[0]))
        out.push_back(static_cast<int>(k));
    }
  return out;
}

TEST(RandomFailuresRun, RecordedMeasuresEqualAnOwnEnumerationAtEveryStep) {
  const RunReport report = RunExample("attacks/random_failures.yaml");
  const Json& run = report.result;
  ASSERT_GT(run["steps"].size(), 1u);
  for (const Json& step : run["steps"]) {
    const std::vector<Pattern> patterns = Patterns(run, step, 0.1);
    const std::string at = "step " + std::to_string(step["step"].get<int>());
    EXPECT_NEAR(step["follower_value"].get<double>(), Expected(patterns), 1e-12) << at;
    EXPECT_EQ(step["follower_details"]["method"], "enumeration") << at;
    EXPECT_EQ(step["follower_details"]["patterns"], 64) << at;
    EXPECT_EQ(step["follower_action"], Json::array()) << "the expectation has no single pattern";
    const Json& compared = step["compared"];
    EXPECT_NEAR(compared["cvar"]["value"].get<double>(), Cvar(patterns, 0.1), 1e-12) << at;
    const double quantile = compared["quantile"]["value"].get<double>();
    EXPECT_NEAR(quantile, Quantile(patterns, 0.1), 1e-12) << at;
    EXPECT_NEAR(Lambda2Without(run, step["weights"], LinksOf(run, compared["quantile"]["action"])),
                quantile, 1e-12)
        << at << ": the quantile's action leaves its value";
    // The mean of the worst 10 % never exceeds the mean of all.
    EXPECT_LE(compared["cvar"]["value"].get<double>(), step["follower_value"].get<double>() + 1e-15);
  }
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string Case3With(const std::string& from, const std::string& to) {
  std::string text = Slurp(ExamplePath("attacks/random_failures.yaml"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string ComposeError(const std::string& text) {
  try {
    Compose(BuiltRegistry(), LoadDocumentString(text, "random_failures.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RandomFailuresRun, OperatorsAnticipateRandomFailuresThroughTheirReactionOnly) {
  // Anticipating by the least value over its patterns would be the worst
  // case (every link failed), not the measure: it offers no action set, and
  // the default anticipation (scenarios) is refused with the way that fits.
  const std::string anticipated = "follower: {plugin: jamming-exact, budget: 2, targets: cross-layer}";
  const std::string error = ComposeError(
      Case3With(anticipated, "follower: {plugin: random-failures, p: 0.1, targets: cross-layer}"));
  EXPECT_THAT(error, HasSubstr("game.players[0].anticipates"));
  EXPECT_THAT(error, HasSubstr("random-failures"));
  EXPECT_THAT(error, HasSubstr("anticipation: reaction"));
  EXPECT_EQ(ComposeError(Case3With(anticipated,
                                   "anticipation: reaction\n        follower: {plugin: "
                                   "random-failures, p: 0.1, targets: cross-layer}")),
            "");
}

TEST(RandomFailuresRun, TheQuantileCannotBeAnticipated) {
  const std::string anticipated = "follower: {plugin: jamming-exact, budget: 2, targets: cross-layer}";
  const std::string error = ComposeError(Case3With(
      anticipated, "anticipation: reaction\n        follower: {plugin: random-failures, p: 0.1, "
                   "targets: cross-layer, measure: quantile, alpha: 0.1}"));
  EXPECT_THAT(error, HasSubstr("game.players[0].anticipates.follower.measure"));
  EXPECT_THAT(error, HasSubstr("quantile cannot be anticipated"));
  EXPECT_THAT(error, HasSubstr("not concave"));
}

TEST(RandomFailuresRun, AnticipatedExampleHasOneBlockPerPatternAndRecordsTheEnumeration) {
  const RunReport report = RunExample("attacks/random_failures_anticipated.yaml");
  const Json& run = report.result;
  ASSERT_GT(run["steps"].size(), 1u);
  int moves = 0;
  for (const Json& step : run["steps"]) {
    const std::vector<Pattern> patterns = Patterns(run, step, 0.1);
    const std::string at = "step " + std::to_string(step["step"].get<int>());
    EXPECT_NEAR(step["follower_value"].get<double>(), Expected(patterns), 1e-12) << at;
    EXPECT_NEAR(step["compared"]["cvar"]["value"].get<double>(), Cvar(patterns, 0.1), 1e-12) << at;
    if (!step.contains("moves")) continue;
    for (const Json& move : step["moves"]) {
      EXPECT_EQ(move["status"], "optimal") << at;
      EXPECT_EQ(move["details"]["attack_blocks"], 64) << at << ": one block per pattern";
      EXPECT_EQ(move["details"]["objective"], "expected") << at;
      EXPECT_EQ(move["details"]["anticipated_actions"], 1) << at << ": one scenario set";
      ++moves;
    }
  }
  EXPECT_GT(moves, 10);
}

TEST(RandomFailuresRun, AnticipatingTooManyPatternsIsRefusedBeforeAnyStep) {
  // Case 3's 12 unprotected links: 4,096 patterns, one block and one α_s
  // each, in each operator's program; the same follower under assess plans
  // nothing of it.
  const std::string anticipated = "follower: {plugin: jamming-exact, budget: 2, targets: cross-layer}";
  const std::string many = "follower: {plugin: random-failures, p: 0.1, targets: all}";
  SetMemoryLimit(MemoryLimit{4.0 * 1024 * 1024 * 1024, "the test's limit"});
  std::string error;
  try {
    Compose(BuiltRegistry(), LoadDocumentString(Case3With(anticipated, "anticipation: reaction\n        " + many),
                                                "random_failures.yaml"));
  } catch (const std::exception& e) {
    error = e.what();
  }
  const std::string assessed =
      ComposeError(Case3With("assess: {plugin: random-failures, p: 0.1, targets: cross-layer}",
                             "assess: {plugin: random-failures, p: 0.1, targets: all}"));
  SetMemoryLimit(std::nullopt);
  EXPECT_THAT(error, HasSubstr("4096 attack blocks, one per failure pattern"));
  EXPECT_THAT(error, HasSubstr("the test's limit"));
  EXPECT_EQ(assessed, "");
}

TEST(RandomFailuresRun, TheRunSummarySaysTheFollowersOwnWords) {
  const std::string dir = TempDir("random-failures-words");
  const CommandResult r =
      RunGig("run " + ExamplePath("attacks/random_failures.yaml") + " -o " + dir + "/out --quiet");
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("final lambda2 expected under random link failures (p = 0.1): "));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("worst anticipated attack")));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("cut []"))) << "the expectation has no action";
}

TEST(RandomFailuresRun, BadKeysAreErrorsAtTheirPath) {
  const std::string assess = "assess: {plugin: random-failures, p: 0.1, targets: cross-layer}";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"assess: {plugin: random-failures, p: .inf}", "assess.p"},
      {"assess: {plugin: random-failures, p: .nan}", "assess.p"},
      {"assess: {plugin: random-failures, p: 1.5}", "assess.p"},
      {"assess: {plugin: random-failures, p: 0.1, alpha: 0.2}", "assess.alpha: alpha applies to measure"},
      {"assess: {plugin: random-failures, p: 0.1, of: robots, targets: all}", "assess.targets"},
      {"assess: {plugin: random-failures, p: 0.1, layers: [uav]}", "assess.layers"},
      {"assess: {plugin: random-failures, p: 0.1, of: robots, layers: [air]}",
       "assess.layers[0]: no layer 'air'"},
      {"assess: {plugin: random-failures, p: 0.1, of: robots, protected_robots: [ugv.9]}",
       "assess.protected_robots[0]: no robot 'ugv.9'"},
      {"assess: {plugin: random-failures, p: 0.1, targets: [[ugv.3, ugv.4]]}",
       "assess.targets[0]: the link ugv.3–ugv.4 is protected"},
      {"assess: {plugin: random-failures, p: 0.1, measure: cvar, alpha: 0}", "assess.alpha"},
  };
  for (const auto& [replacement, expected] : cases)
    EXPECT_THAT(ComposeError(Case3With(assess, replacement)), HasSubstr(expected)) << replacement;
}

}  // namespace
}  // namespace gig::testing
