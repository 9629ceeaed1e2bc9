// The jamming attackers as configured in a run: target lists and budgets
// that make no sense are clear errors (key path, line, exit status 2, nothing
// written); a greedy attacker with report_gap records, at every step, a gap
// that is its value minus the exact one, the exact one checked against a
// brute force over the recorded link weights.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "gig/engine.h"
#include "gig/error.h"
#include "gig/game.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kFollower = "follower: {plugin: jamming-exact, budget: 1, targets: all}";

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// case1.yaml with P1's follower replaced by `follower` and `extra` edits.
std::string WriteCase1With(const std::string& name, const std::string& follower,
                           const std::string& max_steps = "70") {
  std::string text = Slurp(ExamplePath("paper/case1.yaml"));
  const auto at = text.find(kFollower);
  EXPECT_NE(at, std::string::npos) << "case1.yaml no longer contains: " << kFollower;
  if (at != std::string::npos) text.replace(at, kFollower.size(), follower);
  const auto steps = text.find("max_steps: 70");
  if (steps != std::string::npos) text.replace(steps, 13, "max_steps: " + max_steps);
  const std::string path = TempDir("attack-" + name) + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

int LineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

struct BadAttacker {
  std::string name, follower, expected;
};
void PrintTo(const BadAttacker& c, std::ostream* os) { *os << c.name; }

class BadAttackerConfig : public ::testing::TestWithParam<BadAttacker> {};

TEST_P(BadAttackerConfig, FailsWithPathAndLineAndWritesNothing) {
  const BadAttacker& c = GetParam();
  const std::string cfg = WriteCase1With(c.name, c.follower);
  const std::string out = TempDir("attack-out-" + c.name) + "/result";
  CommandResult r = RunGig("run " + cfg + " -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(c.expected));
  const int line = LineOf(cfg, c.follower);
  ASSERT_GT(line, 0);
  EXPECT_THAT(r.output, HasSubstr(cfg + ":" + std::to_string(line) + ":")) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "output written despite the error";
}

const std::string kAt = "game.players[0].anticipates.follower.";

INSTANTIATE_TEST_SUITE_P(
    Case1Variants, BadAttackerConfig,
    ::testing::Values(
        BadAttacker{"unknown_id", "follower: {plugin: jamming-exact, targets: [[uav.1, ugv.9]]}",
                    kAt + "targets[0][1]: no robot 'ugv.9'"},
        BadAttacker{"not_a_link",
                    "follower: {plugin: jamming-exact, targets: [[uav.1, ugv.2], [ugv.1, ugv.5]]}",
                    kAt + "targets[1]: there is no link between ugv.1 and ugv.5"},
        BadAttacker{"protected", "follower: {plugin: jamming-greedy, targets: [[ugv.4, ugv.3]]}",
                    kAt + "targets[0]: the link ugv.4–ugv.3 is protected"},
        BadAttacker{"unknown_word", "follower: {plugin: jamming-exact, targets: cross}",
                    kAt + "targets: expected all, cross-layer, in-layer or a list of links"},
        BadAttacker{"empty_list", "follower: {plugin: jamming-exact, targets: []}",
                    kAt + "targets: expected at least one link"},
        BadAttacker{"budget_over_list",
                    "follower: {plugin: jamming-exact, budget: 3, targets: [[uav.1, ugv.1], "
                    "[uav.2, ugv.2]]}",
                    kAt + "budget: expected an integer ≤ 2 (the links listed in 'targets'"},
        BadAttacker{"greedy_budget_over_set",
                    "follower: {plugin: jamming-greedy-iterative, budget: 8, targets: in-layer}",
                    kAt + "budget: expected an integer ≤ 7"},
        BadAttacker{"unknown_search", "follower: {plugin: jamming-exact, search: exhaustive}",
                    kAt + "search: "}),
    [](const auto& info) { return info.param.name; });

// λ₂ of the recorded network without the links `cut`, from the recorded weights.
double Lambda2Without(const Json& run, const Json& weights, const std::vector<int>& cut) {
  const Json& links = run["model"]["links"];
  std::map<std::string, int> index;
  int count = 0;
  for (const auto& id : run["model"]["robots"]) index[id.get<std::string>()] = count++;
  const int n = static_cast<int>(index.size());
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < links.size(); ++k) {
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    const int a = index.at(links[k]["robots"][0]), b = index.at(links[k]["robots"][1]);
    const double w = weights[k];
    l(a, a) += w, l(b, b) += w, l(a, b) -= w, l(b, a) -= w;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(l, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

TEST(AttackRecording, GreedyWithReportGapRecordsTheGapToTheBruteForceOptimum) {
  const std::vector<std::pair<std::string, std::string>> listed = {{"uav.1", "ugv.1"},
                                                                   {"uav.1", "ugv.5"},
                                                                   {"uav.2", "ugv.2"},
                                                                   {"ugv.1", "ugv.2"},
                                                                   {"ugv.5", "ugv.6"}};
  std::string list = "[";
  for (const auto& [a, b] : listed) list += (list.size() > 1 ? ", [" : "[") + a + ", " + b + "]";
  list += "]";
  const std::string cfg = WriteCase1With(
      "greedy_gap",
      "follower: {plugin: jamming-greedy, budget: 2, report_gap: true, targets: " + list + "}",
      "6");
  const std::string out = TempDir("attack-greedy-gap") + "/out";
  CommandResult r = RunGig("run " + cfg + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const Json run = Json::parse(Slurp(out + "/run.json"));
  // The listed links' indices in the recorded model.
  std::vector<int> targets;
  const Json& links = run["model"]["links"];
  for (size_t k = 0; k < links.size(); ++k)
    for (const auto& [a, b] : listed)
      if ((links[k]["robots"][0] == a && links[k]["robots"][1] == b) ||
          (links[k]["robots"][0] == b && links[k]["robots"][1] == a))
        targets.push_back(static_cast<int>(k));
  ASSERT_EQ(targets.size(), listed.size());
  ASSERT_EQ(run["steps"].size(), 7u);
  for (const Json& step : run["steps"]) {
    SCOPED_TRACE("step " + std::to_string(step["step"].get<int>()));
    const Json& d = step["follower_details"];
    EXPECT_EQ(d["method"], "greedy");
    EXPECT_EQ(d["budget"], 2);
    EXPECT_EQ(d["candidates"], 5);
    double optimum = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < targets.size(); ++i)
      for (size_t j = i + 1; j < targets.size(); ++j)
        optimum = std::min(optimum, Lambda2Without(run, step["weights"], {targets[i], targets[j]}));
    EXPECT_NEAR(d["exact_value"].get<double>(), optimum, 1e-9);
    EXPECT_NEAR(d["gap"].get<double>(),
                step["follower_value"].get<double>() - d["exact_value"].get<double>(), 1e-12);
    EXPECT_GE(d["gap"].get<double>(), 0.0);
    // The recorded worst attack is two of the listed links.
    ASSERT_EQ(step["follower_action"].size(), 2u);
    for (const auto& pair : step["follower_action"]) {
      const bool listed_link = std::any_of(listed.begin(), listed.end(), [&](const auto& p) {
        return (pair[0] == p.first && pair[1] == p.second) ||
               (pair[0] == p.second && pair[1] == p.first);
      });
      EXPECT_TRUE(listed_link) << pair.dump();
    }
  }
}

}  // namespace
}  // namespace gig::testing

namespace gig::testing {
namespace GIG_TEST_LOCAL {

// `compare` records further attackers at every step: the greedy heuristic's
// λ₂ can never be below the exact worst attack's (the exact one is the
// minimum over the same links), and its cut has budget-many links.
TEST(CompareAttackers, GreedyIsRecordedBesideTheExactAttackAndNeverBelowIt) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  ApplyOverride(doc, "game.schedule.max_steps=12");
  doc.root["compare"] = YAML::Load("[{name: greedy, plugin: jamming-greedy, budget: 1}]");
  const RunReport run = RunDocument(BuiltRegistry(), doc, RunOptions{});
  ASSERT_EQ(run.result["steps"].size(), 13u);
  for (const Json& step : run.result["steps"]) {
    ASSERT_TRUE(step.contains("compared")) << step["step"];
    EXPECT_GE(step["compared"]["greedy"]["value"].get<double>(), step["follower_value"].get<double>() - 1e-12);
    EXPECT_LE(step["compared"]["greedy"]["value"].get<double>(), step["lambda2"].get<double>() + 1e-12);
    EXPECT_EQ(step["compared"]["greedy"]["action"].size(), 1u);
  }
  EXPECT_EQ(run.result["config"]["compare"][0]["name"], "greedy");
}

TEST(CompareAttackers, ANameUsedTwiceIsAnErrorAtItsKey) {
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  doc.root["compare"] = YAML::Load(
      "[{name: g, plugin: jamming-greedy}, {name: g, plugin: jamming-greedy-iterative}]");
  try {
    Compose(BuiltRegistry(), doc);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("compare[1].name"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("used twice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gig::testing
