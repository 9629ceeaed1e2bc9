// random-failures against the brute force of brute_force_failures.h: the
// exact enumeration's expectation, quantile and CVaR (links and robots, on
// the paper's case 1 and random networks of ≤ 12 items), the Monte Carlo
// interval's coverage of the exact value over 100 seeds, the representative
// action, what the follower declares, and its scenario set.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "brute_force_failures.h"
#include "failure_scenarios.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"
#include "random_failures.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::MakeCase1Model;
using testing::MakeRandomModel;
using testing::Outcome;
using testing::RefExpectation;
using testing::RefLowerCvar;
using testing::RefOutcomes;
using testing::RefQuantile;

std::vector<int> LinksOfKind(const Model& m, LinkKind kind) {
  std::vector<int> out;
  for (std::size_t k = 0; k < m.links().size(); ++k)
    if (m.links()[k].kind == kind && !m.links()[k].is_protected) out.push_back(static_cast<int>(k));
  return out;
}

std::vector<int> UnprotectedLinks(const Model& m) {
  std::vector<int> out;
  for (std::size_t k = 0; k < m.links().size(); ++k)
    if (!m.links()[k].is_protected) out.push_back(static_cast<int>(k));
  return out;
}

RandomFailuresOptions Options(double p, RiskMeasure measure = RiskMeasure::kExpected,
                              double alpha = 0.05) {
  RandomFailuresOptions o;
  o.p = p;
  o.measure = measure;
  o.alpha = alpha;
  return o;
}

FailureTargets RobotTargets(const Model& m, std::vector<int> protected_robots = {}) {
  FailureTargets t;
  t.of = FailingItems::kRobots;
  t.robot_may_fail.assign(static_cast<std::size_t>(m.num_robots()), true);
  for (int r : protected_robots) t.robot_may_fail[static_cast<std::size_t>(r)] = false;
  return t;
}

TEST(RandomFailures, ExactExpectationOfCase1CrossLayerLinksEqualsBruteForce) {
  const auto model = MakeCase1Model();  // 12 cross-layer links
  const MasState state(model->initial_positions());
  const std::vector<int> items = LinksOfKind(*model, LinkKind::kCrossLayer);
  ASSERT_EQ(items.size(), 12u);
  for (double p : {0.0, 0.05, 0.3, 0.5, 0.9, 1.0}) {
    RandomFailuresOptions o = Options(p);
    o.targets.links = TargetSpec(TargetSet::kCrossLayer);
    const RandomFailures follower(model, o);
    const FollowerResponse r = follower.BestResponse(state);
    const double truth = RefExpectation(RefOutcomes(*model, model->initial_positions(), items, p, true));
    EXPECT_NEAR(r.value, truth, 1e-12) << "p = " << p;
    EXPECT_EQ(r.details["method"], "enumeration");
    EXPECT_EQ(r.action, nullptr) << "the expectation has no single pattern";
    // Patterns of probability 0 are skipped: one pattern left at p = 0 and p = 1.
    EXPECT_EQ(r.details["patterns"].get<long>(), p == 0.0 || p == 1.0 ? 1L : 4096L) << p;
  }
}

TEST(RandomFailures, ExactExpectationQuantileAndCvarOnRandomNetworksEqualBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto model = MakeRandomModel(rng, 2, 4, 0.45);
    const std::vector<int> items = UnprotectedLinks(*model);
    if (items.size() > 12) continue;
    const double p = unit(rng), alpha = 0.02 + 0.9 * unit(rng);
    const std::vector<Outcome> truth = RefOutcomes(*model, model->initial_positions(), items, p, true);
    const MasState state(model->initial_positions());
    const double expected = RandomFailures(model, Options(p)).BestResponse(state).value;
    EXPECT_NEAR(expected, RefExpectation(truth), 1e-12) << trial;
    const FollowerResponse q =
        RandomFailures(model, Options(p, RiskMeasure::kQuantile, alpha)).BestResponse(state);
    EXPECT_NEAR(q.value, RefQuantile(truth, alpha), 1e-12) << trial << " α = " << alpha;
    const double cvar =
        RandomFailures(model, Options(p, RiskMeasure::kCvar, alpha)).BestResponse(state).value;
    EXPECT_NEAR(cvar, RefLowerCvar(truth, alpha), 1e-12) << trial << " α = " << alpha;
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(RandomFailures, RobotFailuresRemoveTheRobotAndEqualBruteForce) {
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  // Every robot but ugv.3 (index 4) may fail: 7 items, 128 patterns.
  std::vector<int> items = {0, 1, 2, 3, 5, 6, 7};
  for (double p : {0.1, 0.4}) {
    for (RiskMeasure measure : {RiskMeasure::kExpected, RiskMeasure::kQuantile, RiskMeasure::kCvar}) {
      RandomFailuresOptions o = Options(p, measure, 0.2);
      o.targets = RobotTargets(*model, {4});
      const FollowerResponse r = RandomFailures(model, o).BestResponse(state);
      const std::vector<Outcome> truth =
          RefOutcomes(*model, model->initial_positions(), items, p, false);
      const double want = measure == RiskMeasure::kExpected ? RefExpectation(truth)
                          : measure == RiskMeasure::kQuantile ? RefQuantile(truth, 0.2)
                                                              : RefLowerCvar(truth, 0.2);
      EXPECT_NEAR(r.value, want, 1e-12) << ToString(measure) << " p = " << p;
    }
  }
}

TEST(RandomFailures, TheQuantilesActionIsAPatternThatLeavesItsValue) {
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  for (bool links : {true, false}) {
    RandomFailuresOptions o = Options(0.3, RiskMeasure::kQuantile, 0.1);
    o.targets.links = TargetSpec(TargetSet::kCrossLayer);  // 12 links: enumerated
    if (!links) o.targets = RobotTargets(*model);
    const FollowerResponse r = RandomFailures(model, o).BestResponse(state);
    auto* attack = dynamic_cast<const NetworkAttack*>(r.action.get());
    ASSERT_NE(attack, nullptr);
    EXPECT_EQ(links, attack->robots().empty());
    // Described as the jammers' cuts ([[id, id], ...]) or the robot attackers' ({"robots": [...]}).
    EXPECT_EQ(!links, attack->ToJson().is_object() && attack->ToJson().contains("robots"));
    const double left = Lambda2AfterAttack(*model, StateNetwork(*model, state), attack->links(),
                                           attack->robots());
    EXPECT_NEAR(left, r.value, 1e-12);
    EXPECT_GT(r.details["pattern_probability"].get<double>(), 0.0);
  }
}

TEST(RandomFailures, DeclaresNatureWithItsOwnValue) {
  const auto model = MakeCase1Model();
  RandomFailuresOptions o = Options(0.1);
  o.targets.links = TargetSpec(TargetSet::kCrossLayer);
  FollowerProperties p = RandomFailures(model, o).Properties();
  EXPECT_FALSE(p.minimises_leader_value);
  EXPECT_FALSE(p.finite_actions);
  EXPECT_TRUE(p.exact) << "12 cross-layer links ≤ exact_up_to 16: every state is enumerated";
  EXPECT_EQ(p.action.items, std::vector<std::string>{kLinksItem});
  EXPECT_EQ(p.action.value_rule, "") << "a risk measure is never recomputed from one action";
  o.exact_up_to = 11;
  EXPECT_FALSE(RandomFailures(model, o).Properties().exact);
  o.targets = RobotTargets(*model);
  p = RandomFailures(model, o).Properties();
  EXPECT_EQ(p.action.items, std::vector<std::string>{kRobotsItem});
}

TEST(RandomFailures, AStatesLostRobotsJammedAndProtectedLinksCannotFail) {
  const auto model = MakeCase1Model();
  MasState state(model->initial_positions());
  state.failed().insert(0);   // uav.1: its 7 links are gone
  state.jammed().insert(14);  // uav.2–ugv.1 (link 0: uav, 1..7: ugv, 7 protected; 8..13: uav.1's, 14..19: uav.2's)
  state.hardened().insert(15);
  RandomFailuresOptions o = Options(0.25);
  const RandomFailures follower(model, o);
  const FollowerResponse r = follower.BestResponse(state);
  // 20 links − 7 of uav.1 − 1 protected − 1 jammed − 1 hardened = 10.
  EXPECT_EQ(r.details["items"].get<int>(), 10);
  std::vector<int> items;
  for (int k = 0; k < 20; ++k)
    if (k != 0 && k != 7 && !(k >= 8 && k <= 13) && k != 14 && k != 15) items.push_back(k);
  ASSERT_EQ(items.size(), 10u);
  // The truth on the state's network: uav.1 gone, link 14 cut (RefOutcomes'
  // patterns on top of the state's losses).
  const std::vector<double> w = testing::RefWeights(*model, model->initial_positions());
  double truth = 0.0;
  for (long mask = 0; mask < (1L << 10); ++mask) {
    std::vector<int> cut = {14};
    double probability = 1.0;
    for (int i = 0; i < 10; ++i) {
      const bool fails = (mask >> i) & 1L;
      probability *= fails ? 0.25 : 0.75;
      if (fails) cut.push_back(items[static_cast<std::size_t>(i)]);
    }
    truth += probability * testing::RefRemainingLambda2(*model, w, cut, {0});
  }
  EXPECT_NEAR(r.value, truth, 1e-12);
}

// How many of `seeds` seeds (1, 2, ...) give an interval that holds `exact`.
int Covered(const std::shared_ptr<const Model>& model, RandomFailuresOptions o, double exact,
            int seeds) {
  const MasState state(model->initial_positions());
  int covered = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    o.seed = static_cast<std::uint64_t>(seed);
    const FollowerResponse r = RandomFailures(model, o).BestResponse(state);
    EXPECT_EQ(r.details["method"], "monte-carlo");
    const Json& interval = r.details["interval"];
    const double lower = interval[0].get<double>();
    const double upper = interval[1].is_null() ? INFINITY : interval[1].get<double>();
    EXPECT_LE(lower, r.value);
    EXPECT_GE(upper, r.value);
    covered += lower <= exact && exact <= upper ? 1 : 0;
  }
  return covered;
}

// Monte Carlo (exact_up_to 0) on uav.1's six links to the UGVs (64
// patterns, so that 1,000 seeds stay fast), each failing with p = 0.3.
struct CoverageCase {
  std::shared_ptr<const Model> model = MakeCase1Model();
  std::vector<int> items = {8, 9, 10, 11, 12, 13};
  std::vector<Outcome> truth = RefOutcomes(*model, model->initial_positions(), items, 0.3, true);
  RandomFailuresOptions MonteCarloOptions(RiskMeasure measure, double alpha) const {
    RandomFailuresOptions o = Options(0.3, measure, alpha);
    o.targets.links = TargetSpec::List(items);
    o.exact_up_to = 0;
    o.samples = 400;
    return o;
  }
};

// A 95 % interval covers in 95 % of seeds; 93 % of 1,000 seeds is the
// issue's 93 of 100 with a tenth of its chance spread (a true 95 % interval
// misses it with probability < 0.2 %).
TEST(RandomFailures, MonteCarloIntervalOfTheExpectationCoversTheExactValueIn93PercentOfSeeds) {
  const CoverageCase c;
  const int covered = Covered(c.model, c.MonteCarloOptions(RiskMeasure::kExpected, 0.05),
                              RefExpectation(c.truth), 1000);
  EXPECT_GE(covered, 930);
  std::cout << "expectation: covered in " << covered << " of 1000 seeds\n";
  // And the count as written: seeds 1 to 100 alone.
  EXPECT_GE(Covered(c.model, c.MonteCarloOptions(RiskMeasure::kExpected, 0.05), RefExpectation(c.truth), 100), 93);
}

TEST(RandomFailures, MonteCarloIntervalOfTheQuantileCoversTheExactValueIn93PercentOfSeeds) {
  const CoverageCase c;
  const int covered = Covered(c.model, c.MonteCarloOptions(RiskMeasure::kQuantile, 0.1),
                              RefQuantile(c.truth, 0.1), 1000);
  EXPECT_GE(covered, 930);
  std::cout << "quantile: covered in " << covered << " of 1000 seeds\n";
}

// The CVaR's interval is distribution free (the DKW band), so it holds even
// where the 10 % quantile falls between two atoms of this distribution.
TEST(RandomFailures, MonteCarloIntervalOfTheCvarCoversTheExactValueIn93PercentOfSeeds) {
  const CoverageCase c;
  const int covered =
      Covered(c.model, c.MonteCarloOptions(RiskMeasure::kCvar, 0.1), RefLowerCvar(c.truth, 0.1), 1000);
  EXPECT_GE(covered, 930);
  std::cout << "cvar: covered in " << covered << " of 1000 seeds\n";
}

RandomFailuresOptions MonteCarlo(double p, RiskMeasure measure, double alpha) {
  RandomFailuresOptions o = Options(p, measure, alpha);
  o.targets.links = TargetSpec(TargetSet::kCrossLayer);
  o.exact_up_to = 0;  // Monte Carlo on the 12 links
  o.samples = 400;
  return o;
}

TEST(RandomFailures, MonteCarloIsTheSameForTheSameSeed) {
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  RandomFailuresOptions o = MonteCarlo(0.3, RiskMeasure::kExpected, 0.05);
  const FollowerResponse a = RandomFailures(model, o).BestResponse(state);
  const FollowerResponse b = RandomFailures(model, o).BestResponse(state);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.details, b.details);
  o.seed = 2;
  EXPECT_NE(RandomFailures(model, o).BestResponse(state).value, a.value);
}

TEST(RandomFailures, ScenarioSetWeighsEveryPatternByItsProbabilityOrShare) {
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  for (int exact_up_to : {16, 0}) {
    RandomFailuresOptions o = MonteCarlo(0.3, RiskMeasure::kExpected, 0.05);
    o.exact_up_to = exact_up_to;
    auto follower = std::make_shared<const RandomFailures>(model, o);
    const FailureScenarioSet set(follower);
    const WeightedScenarios s = set.Weighted(state);
    ASSERT_EQ(s.actions.size(), s.weights.size());
    EXPECT_EQ(set.Actions(state).size(), s.actions.size());
    double total = 0.0, mean = 0.0;
    for (std::size_t k = 0; k < s.actions.size(); ++k) {
      total += s.weights[k];
      auto* cut = dynamic_cast<const LinkCut*>(s.actions[k].get());
      ASSERT_NE(cut, nullptr);
      const double left = Lambda2AfterAttack(*model, StateNetwork(*model, state), cut->links(), {});
      EXPECT_NEAR(left, s.lambda2[k], 1e-12);
      mean += s.weights[k] * left;
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    // Σ w_s λ₂(s): the follower's expectation, exact or estimated.
    EXPECT_NEAR(mean, follower->BestResponse(state).value, 1e-12) << exact_up_to;
    EXPECT_EQ(s.details["scenarios"].get<std::size_t>(), s.actions.size());
    if (exact_up_to == 16) EXPECT_EQ(s.actions.size(), 4096u);
    if (exact_up_to == 0) EXPECT_LT(s.actions.size(), 400u) << "repeated draws are one scenario";
  }
}

}  // namespace
}  // namespace gig::mas

