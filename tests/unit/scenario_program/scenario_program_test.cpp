// The MAS operator anticipating random failures (docs/model.md §21): the
// sample-average program, one α_s per failure pattern, against truths
// computed here, not by gig:
//   - one scenario of weight 1 is the robust program of that attack (the same
//     program, entry by entry, and the same solution);
//   - on the paper's case 1 with a few links (or robots) failing, every
//     pattern enumerated by the test, the returned value equals
//     Σ_s P(s) λ₂(L_s(x*)) at the returned move x*, with the linearised
//     weights w′ = f(Z) + f′(Z)(Z′ − Z) of the operator's program (the test's
//     own weight formula, Laplacian and dense eigen-solve) to 1e-6; and it is
//     ≥ the same expectation at the move the non-anticipating operator makes
//     from the same state (both moves satisfy the same constraints, and the
//     program maximises this linearised expectation over them: that is what
//     can be claimed, not optimality under the true weights);
//   - with measure cvar, the value equals CVaR_α of those per-pattern λ₂ by
//     Rockafellar and Uryasev's max over t (brute_force_failures.h), and is
//     ≥ that CVaR at the naive move.
//   - under Monte Carlo, each distinct pattern drawn is one scenario whose
//     weight is its share of the draws, and the value is their weighted λ₂.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../random_failures/brute_force_failures.h"
#include "csdp_solver.h"
#include "failure_scenarios.h"
#include "gig/mas/attack_scenarios.h"
#include "gig/mas/operator_program.h"
#include "../../../games/mas_connectivity/src/operator_player.h"
#include "random_failures.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::MakeCase1Model;
using testing::Outcome;
using testing::PaperWeight;
using testing::RefExpectation;
using testing::RefLowerCvar;
using testing::RefRemainingLambda2;

// Case 1's links (test_models.h): 0 uav.1–uav.2, 1…7 the UGV links (7 is the
// protected ugv.3–ugv.4), 8…13 uav.1 to ugv.1…6, 14…19 uav.2 to ugv.1…6.
const std::vector<int> kFailingLinks = {1, 4, 8, 13, 19};  // 32 patterns
const std::vector<int> kFailingRobots = {0, 3, 6};        // uav.1, ugv.2, ugv.5: 8 patterns
const std::vector<int> kUgvs = {2, 3, 4, 5, 6, 7};
const std::vector<int> kUavs = {0, 1};

std::shared_ptr<const RandomFailuresWithScenarios> Failures(std::shared_ptr<const Model> model,
                                                            bool links, double p,
                                                            RiskMeasure measure, double alpha) {
  RandomFailuresOptions o;
  o.p = p;
  o.measure = measure;
  o.alpha = alpha;
  if (links) {
    o.targets.links = TargetSpec::List(kFailingLinks);
  } else {
    o.targets.of = FailingItems::kRobots;
    o.targets.robot_may_fail.assign(static_cast<std::size_t>(model->num_robots()), false);
    for (int r : kFailingRobots) o.targets.robot_may_fail[static_cast<std::size_t>(r)] = true;
  }
  return std::make_shared<RandomFailuresWithScenarios>(std::move(model), o);
}

// The full n×3 displacement of a response's move.
Eigen::MatrixXd FullMove(const Model& model, const Response& r) {
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(model.num_robots(), 3);
  auto* move = dynamic_cast<const Displacement*>(r.move.get());
  if (!move) return full;
  for (std::size_t k = 0; k < move->robots().size(); ++k)
    full.row(move->robots()[k]) = move->deltas().row(static_cast<Eigen::Index>(k));
  return full;
}

// w′ = f(Z) + f′(Z)·2(δᵢ − δⱼ)ᵀ(xᵢ − xⱼ): the weights the operator's program
// sees after the move (operator_program.h), by the paper's formula.
std::vector<double> RefLinearisedWeights(const Model& model, const Eigen::MatrixXd& x,
                                      const Eigen::MatrixXd& delta) {
  const PaperWeight f{0.1, 2.0, 6.0};
  std::vector<double> w;
  for (const Link& l : model.links()) {
    const Eigen::RowVector3d dx = x.row(l.i) - x.row(l.j);
    const Eigen::RowVector3d dd = delta.row(l.i) - delta.row(l.j);
    const double z = dx.squaredNorm();
    w.push_back(f.Value(z) + f.Derivative(z) * 2.0 * dd.dot(dx));
  }
  return w;
}

// Every pattern of the failing items, its probability and λ₂ of what
// remains under the weights `w`, enumerated by a bitmask.
std::vector<Outcome> Outcomes(const Model& model, const std::vector<double>& w, bool links,
                              double p) {
  const std::vector<int>& items = links ? kFailingLinks : kFailingRobots;
  const int m = static_cast<int>(items.size());
  std::vector<Outcome> out;
  for (int mask = 0; mask < (1 << m); ++mask) {
    std::vector<int> failed;
    double probability = 1.0;
    for (int i = 0; i < m; ++i) {
      const bool fails = (mask >> i) & 1;
      probability *= fails ? p : 1.0 - p;
      if (fails) failed.push_back(items[static_cast<std::size_t>(i)]);
    }
    out.push_back({links ? RefRemainingLambda2(model, w, failed, {})
                         : RefRemainingLambda2(model, w, {}, failed),
                   probability});
  }
  return out;
}

double Measure(const std::vector<Outcome>& o, RiskMeasure measure, double alpha) {
  return measure == RiskMeasure::kCvar ? RefLowerCvar(o, alpha) : RefExpectation(o);
}

struct Setting {
  const char* name;
  std::vector<int> controls;
  Formulation formulation;
  bool links;
  RiskMeasure measure;
  double alpha;
};

std::vector<Setting> Settings() {
  const auto lin = Formulation::kLinearized, paper = Formulation::kPaper;
  const auto expected = RiskMeasure::kExpected, cvar = RiskMeasure::kCvar;
  return {
      {"ugv, linearized, links, expected", kUgvs, lin, true, expected, 1.0},
      {"ugv, paper, links, expected", kUgvs, paper, true, expected, 1.0},
      {"uav, paper, links, expected", kUavs, paper, true, expected, 1.0},
      {"ugv, linearized, robots, expected", kUgvs, lin, false, expected, 1.0},
      {"ugv, linearized, links, cvar 0.1", kUgvs, lin, true, cvar, 0.1},
      {"ugv, paper, links, cvar 0.35", kUgvs, paper, true, cvar, 0.35},
      {"uav, paper, links, cvar 0.2", kUavs, paper, true, cvar, 0.2},
      {"ugv, linearized, robots, cvar 0.3", kUgvs, lin, false, cvar, 0.3},
  };
}

TEST(ScenarioProgram, OneScenarioOfWeightOneIsTheRobustProgramOfThatAttack) {
  const auto model = MakeCase1Model();
  CsdpSolver solver;
  for (Formulation f : {Formulation::kLinearized, Formulation::kPaper})
    for (const AnticipatedAttack& attack :
         {AnticipatedAttack({8, 13}), AnticipatedAttack({1}, {3}), AnticipatedAttack({}, {0})}) {
      OperatorProblem robust;
      robust.model = model.get();
      robust.positions = model->initial_positions();
      robust.controlled = kUgvs;
      robust.max_move = 0.2;
      robust.formulation = f;
      robust.attacks = {attack};
      OperatorProblem scenario = robust;
      scenario.scenarios = {{1.0}, 1.0};
      const OperatorProgram a = BuildOperatorProgram(robust);
      const OperatorProgram b = BuildOperatorProgram(scenario);
      ASSERT_EQ(a.program.num_variables(), b.program.num_variables());
      EXPECT_EQ(a.program.objective(), b.program.objective());
      ASSERT_EQ(a.program.lmis().size(), b.program.lmis().size());
      for (std::size_t k = 0; k < a.program.lmis().size(); ++k) {
        const LmiBlock &x = a.program.lmis()[k], &y = b.program.lmis()[k];
        EXPECT_EQ(x.constant, y.constant) << k;
        ASSERT_EQ(x.coefficients.size(), y.coefficients.size());
        for (std::size_t i = 0; i < x.coefficients.size(); ++i)
          EXPECT_EQ(Eigen::MatrixXd(x.coefficients[i]), Eigen::MatrixXd(y.coefficients[i]))
              << k << ", " << i;
      }
      const SolveResult ra = solver.Solve(a.program), rb = solver.Solve(b.program);
      ASSERT_EQ(ra.status, SolveStatus::kOptimal) << ra.solver_message;
      EXPECT_EQ(ra.y, rb.y);
      EXPECT_EQ(a.ValueAt(ra.y), ra.y(0));
      // CVaR of one outcome is that outcome: another program, the same value.
      scenario.scenarios.tail = 0.3;
      const OperatorProgram c = BuildOperatorProgram(scenario);
      const SolveResult rc = solver.Solve(c.program);
      ASSERT_EQ(rc.status, SolveStatus::kOptimal) << rc.solver_message;
      EXPECT_NEAR(c.ValueAt(rc.y), ra.y(0), 1e-6);
    }
}

TEST(ScenarioProgram, OneScenarioSetThroughThePlayerIsTheRobustResponse) {
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  CsdpSolver solver;
  OperatorPlayer player(model, kUgvs, 0.2, Formulation::kPaper);
  auto cut = std::make_shared<LinkCut>(std::vector<int>{8, 13}, Json::array());
  const Response robust = player.BestResponse(state, {cut}, solver);
  const auto set = std::make_shared<AttackScenarioSet>(
      std::vector<std::shared_ptr<const NetworkAttack>>{cut}, std::vector<double>{1.0}, 1.0,
      Json::object());
  const Response scenario = player.BestResponse(state, {set}, solver);
  ASSERT_EQ(robust.solve.status, SolveStatus::kOptimal);
  EXPECT_EQ(robust.value, scenario.value);
  EXPECT_EQ(robust.move->ToJson(), scenario.move->ToJson());
}

TEST(ScenarioProgram, ValueIsTheMeasureOfEveryPatternsLambda2AtTheMoveAndBeatsTheNaiveMove) {
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  const Eigen::MatrixXd& x = model->initial_positions();
  CsdpSolver solver;
  const double p = 0.2;
  for (const Setting& s : Settings()) {
    SCOPED_TRACE(s.name);
    const auto failures = Failures(model, s.links, p, s.measure, s.alpha);
    ASSERT_TRUE(failures->Properties().reaction);
    const auto reaction = failures->Reaction(state);
    auto* set = dynamic_cast<const AttackScenarioSet*>(reaction.get());
    ASSERT_NE(set, nullptr);
    const std::size_t patterns = std::size_t{1} << (s.links ? kFailingLinks : kFailingRobots).size();
    ASSERT_EQ(set->scenarios().size(), patterns) << "every pattern has probability > 0";

    OperatorPlayer player(model, s.controls, 0.2, s.formulation);
    const Response r = player.BestResponse(state, {reaction}, solver);
    ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
    EXPECT_EQ(r.details["attack_blocks"].get<int>(), static_cast<int>(patterns));
    const Eigen::MatrixXd moved = FullMove(*model, r);
    EXPECT_GT(moved.norm(), 1e-3) << "the operator moves";
    const double at_move =
        Measure(Outcomes(*model, RefLinearisedWeights(*model, x, moved), s.links, p), s.measure, s.alpha);
    EXPECT_NEAR(r.value, at_move, 1e-6);

    OperatorPlayer naive(model, s.controls, 0.2, s.formulation);
    const Response n = naive.BestResponse(state, {}, solver);
    ASSERT_EQ(n.solve.status, SolveStatus::kOptimal) << n.solve.solver_message;
    const double at_naive = Measure(
        Outcomes(*model, RefLinearisedWeights(*model, x, FullMove(*model, n)), s.links, p), s.measure,
        s.alpha);
    EXPECT_GE(r.value, at_naive - 1e-7);
    std::printf("%s: value %.9f, own measure at its move %.9f (|Δ| %.2g), at the naive move %.9f\n",
                s.name, r.value, at_move, std::abs(r.value - at_move), at_naive);
  }
}

TEST(ScenarioProgram, MonteCarloScenariosAreWeightedByTheirShareOfTheDraws) {
  // Above exact_up_to the scenarios are the distinct patterns drawn, each
  // weighted by how often it was drawn: the value is Σ_s (n_s/N) λ₂(L_s(x*)).
  const auto model = MakeCase1Model();
  const MasState state(model->initial_positions());
  CsdpSolver solver;
  RandomFailuresOptions o;
  o.p = 0.3;
  o.targets.links = TargetSpec::List(kFailingLinks);
  o.exact_up_to = 0;
  o.samples = 40;
  o.seed = 3;
  const auto failures = std::make_shared<RandomFailuresWithScenarios>(model, o);
  const auto reaction = failures->Reaction(state);
  auto* set = dynamic_cast<const AttackScenarioSet*>(reaction.get());
  ASSERT_NE(set, nullptr);
  ASSERT_LT(set->scenarios().size(), 40u) << "repeated draws are one scenario";
  OperatorPlayer player(model, kUgvs, 0.2, Formulation::kLinearized);
  const Response r = player.BestResponse(state, {reaction}, solver);
  ASSERT_EQ(r.solve.status, SolveStatus::kOptimal) << r.solve.solver_message;
  const std::vector<double> w =
      RefLinearisedWeights(*model, model->initial_positions(), FullMove(*model, r));
  double expected = 0.0, total = 0.0;
  for (std::size_t s = 0; s < set->scenarios().size(); ++s) {
    const double draws = set->weights()[s] * 40.0;
    EXPECT_NEAR(draws, std::round(draws), 1e-9) << "a share of 40 draws";
    total += set->weights()[s];
    expected += set->weights()[s] * RefRemainingLambda2(*model, w, set->scenarios()[s]->links(), {});
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(r.value, expected, 1e-6);
}

TEST(ScenarioProgram, WeightsThatDoNotMatchTheAttacksAreRefused) {
  const auto model = MakeCase1Model();
  OperatorProblem pb;
  pb.model = model.get();
  pb.positions = model->initial_positions();
  pb.controlled = kUgvs;
  pb.attacks = {AnticipatedAttack({8}), AnticipatedAttack({9})};
  pb.scenarios = {{1.0}, 1.0};
  EXPECT_THROW(BuildOperatorProgram(pb), SolverError);
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::mas
