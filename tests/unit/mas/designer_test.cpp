// The network designer (mas-designer) and the protected set it changes, a
// part of the MAS state: its decisions are every k-subset of its candidates;
// a protected link is never cut by any jammer; its value in a state is the
// exact jammer's on a model that protects the same links; only a player
// controlling "protected-links" may change them. References are computed
// here from the definition (own Laplacian, own λ₂, own subsets).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "../../../games/mas_connectivity/src/designer_player.h"
#include "../../../games/mas_connectivity/src/operator_player.h"
#include "csdp_solver.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/solver.h"
#include "jamming_exact.h"
#include "jamming_greedy.h"
#include "test_models.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::Binomial;
using testing::MakeCase1Model;
using testing::PaperWeight;
using testing::RefLambda2;
using testing::RefLaplacian;

// λ₂ of `model` at `x` without the links in `cut`, from the definition.
double RefLambda2Without(const Model& model, const Eigen::MatrixXd& x, const std::set<int>& cut) {
  const PaperWeight f;
  std::vector<std::pair<int, int>> edges;
  std::vector<double> w;
  for (size_t k = 0; k < model.links().size(); ++k) {
    if (cut.count(static_cast<int>(k))) continue;
    const Link& l = model.links()[k];
    edges.emplace_back(l.i, l.j);
    w.push_back(f.Value((x.row(l.i) - x.row(l.j)).squaredNorm()));
  }
  return RefLambda2(RefLaplacian(model.num_robots(), edges, w));
}

// The worst single cut's λ₂ when the links in `shielded` (and the model's
// protected ones) cannot be cut: every other link tried.
double RefWorstSingleCut(const Model& model, const Eigen::MatrixXd& x, const std::set<int>& shielded) {
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
    if (!model.links()[k].is_protected && !shielded.count(k))
      worst = std::min(worst, RefLambda2Without(model, x, {k}));
  return worst;
}

// The links the case-1 model does not protect: the designer's default candidates.
std::vector<int> Unprotected(const Model& model) {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
    if (!model.links()[k].is_protected) out.push_back(k);
  return out;
}

// Case 1's model with link `extra` protected as well (model.protected_links).
std::shared_ptr<const Model> WithProtected(const Model& m, int extra) {
  std::vector<Link> links = m.links();
  links[static_cast<size_t>(extra)].is_protected = true;
  auto weight = std::make_shared<ExponentialDecay>(0.1, 2.0, 6.0, false, false);  // case 1's
  return std::make_shared<Model>(m.layers(), m.robot_ids(), m.initial_positions(), links,
                                 m.cross_layer_min_distance(), weight);
}

struct Fixture {
  std::shared_ptr<const Model> model = MakeCase1Model();
  std::shared_ptr<const MasGame> game = std::make_shared<MasGame>(model);
  std::shared_ptr<ExactJammer> exact = std::make_shared<ExactJammer>(model, 1, TargetSet::kAll);
  DesignerPlayer Designer(int k) const { return DesignerPlayer(game, Unprotected(*model), k, exact); }
};

const LinkProtection& AsProtection(const std::shared_ptr<const Move>& move) {
  auto* p = dynamic_cast<const LinkProtection*>(move.get());
  if (!p) throw std::runtime_error("a decision is not a LinkProtection");
  return *p;
}

TEST(Designer, DecisionsAreEveryKSubsetOfTheCandidatesOnceInLexicographicOrder) {
  const Fixture f;
  const std::vector<int> candidates = Unprotected(*f.model);
  ASSERT_EQ(candidates.size(), 19u);  // case 1: 20 links, ugv.3–ugv.4 protected
  for (int k = 1; k <= 3; ++k) {
    SCOPED_TRACE("k = " + std::to_string(k));
    const DesignerPlayer designer = f.Designer(k);
    const MasState start(f.model->initial_positions());
    const auto decisions = designer.Decisions(start);
    ASSERT_EQ(static_cast<long>(decisions.size()), Binomial(19, k));
    std::vector<int> previous;
    for (const auto& d : decisions) {
      const std::set<int>& links = AsProtection(d).links();
      ASSERT_EQ(static_cast<int>(links.size()), k);
      for (int l : links)
        EXPECT_TRUE(std::binary_search(candidates.begin(), candidates.end(), l)) << l;
      const std::vector<int> subset(links.begin(), links.end());
      // Strictly increasing: distinct, and with C(19, k) of them, every subset.
      EXPECT_TRUE(previous.empty() || previous < subset);
      previous = subset;
      EXPECT_EQ(d->ToJson()["protect"].size(), static_cast<size_t>(k));
    }
    // Absolute decisions: the same list from a state that already protects links.
    MasState hardened(f.model->initial_positions());
    hardened.hardened() = {candidates[0], candidates[5]};
    const auto again = designer.Decisions(hardened);
    ASSERT_EQ(again.size(), decisions.size());
    for (size_t i = 0; i < again.size(); ++i)
      EXPECT_EQ(AsProtection(again[i]).links(), AsProtection(decisions[i]).links());
  }
}

TEST(Designer, AProtectionMoveReplacesTheHardenedSetAndChangesTheState) {
  const Fixture f;
  const DesignerPlayer designer = f.Designer(1);
  MasState s(f.model->initial_positions());
  const MasState before = s;
  designer.ProtectionMove({3})->ApplyTo(s);
  EXPECT_EQ(s.hardened(), std::set<int>({3}));
  designer.ProtectionMove({5, 9})->ApplyTo(s);
  EXPECT_EQ(s.hardened(), std::set<int>({5, 9}));  // absolute, not added to {3}
  // The model's protected link stays protected whatever the designer does.
  const std::vector<bool> prot = ProtectedLinks(*f.model, s);
  for (int k = 0; k < static_cast<int>(f.model->links().size()); ++k)
    EXPECT_EQ(prot[k], f.model->links()[k].is_protected || k == 5 || k == 9) << k;
  // Same positions, another protected set: a different state.
  EXPECT_GE(s.DistanceTo(before), 1.0);
  EXPECT_GE(before.DistanceTo(s), 1.0);
  EXPECT_EQ(s.DistanceTo(*s.Clone()), 0.0);
}

TEST(Designer, EveryJammerSkipsAProtectedLink) {
  const Fixture f;
  const Eigen::MatrixXd& x = f.model->initial_positions();
  const DesignerPlayer designer = f.Designer(1);
  const GreedyJammer greedy(f.model, 1, TargetSet::kAll, false, false);
  const GreedyJammer iterative(f.model, 1, TargetSet::kAll, true, false);
  for (int link : Unprotected(*f.model)) {
    SCOPED_TRACE("protected " + std::to_string(link));
    MasState s(x);
    designer.ProtectionMove({link})->ApplyTo(s);
    // Its action set (what an operator anticipates): the 18 other links.
    const auto actions = f.exact->Actions(s);
    EXPECT_EQ(actions.size(), 18u);
    for (const auto& a : actions) {
      const auto& cut = dynamic_cast<const LinkCut&>(*a).links();
      EXPECT_EQ(std::count(cut.begin(), cut.end(), link), 0);
    }
    const AttackResponse best = f.exact->BestResponse(s);
    EXPECT_NE(dynamic_cast<const LinkCut&>(*best.action).links(), std::vector<int>{link});
    EXPECT_NEAR(best.value, RefWorstSingleCut(*f.model, x, {link}), 1e-10);
    for (const GreedyJammer* g : {&greedy, &iterative}) {
      const auto reply = g->BestResponse(s);  // kept: the cut lives in its action
      const auto& cut = dynamic_cast<const LinkCut&>(*reply.action).links();
      EXPECT_EQ(std::count(cut.begin(), cut.end(), link), 0);
    }
  }
  // Two links shielded, budget 2: no cut contains either.
  const ExactJammer two(f.model, 2, TargetSet::kAll);
  MasState s(x);
  const auto worst = dynamic_cast<const LinkCut&>(*two.BestResponse(s).action).links();
  ASSERT_EQ(worst.size(), 2u);
  designer.ProtectionMove({worst[0], worst[1]})->ApplyTo(s);
  EXPECT_EQ(static_cast<long>(two.Actions(s).size()), Binomial(17, 2));
  const auto next = dynamic_cast<const LinkCut&>(*two.BestResponse(s).action).links();
  for (int l : next) EXPECT_TRUE(l != worst[0] && l != worst[1]) << l;
}

TEST(Designer, ValueAtIsTheExactJammersValueOnAModelThatProtectsTheLink) {
  const Fixture f;
  const DesignerPlayer designer = f.Designer(1);
  // At the start and at moved positions (the operators' play changes them).
  Eigen::MatrixXd moved = f.model->initial_positions();
  moved.row(0) += Eigen::RowVector3d(0.15, -0.1, 0.0);
  moved.row(6) += Eigen::RowVector3d(-0.2, 0.05, 0.0);
  for (const Eigen::MatrixXd& x : {f.model->initial_positions(), moved}) {
    for (int link : Unprotected(*f.model)) {
      SCOPED_TRACE("protected " + std::to_string(link));
      const auto with = WithProtected(*f.model, link);
      const double expected = ExactJammer(with, 1, TargetSet::kAll).BestResponse(MasState(x)).value;
      MasState s(x);
      designer.ProtectionMove({link})->ApplyTo(s);
      EXPECT_EQ(designer.ValueAt(s, nullptr), expected);  // the same network, the same cut
      EXPECT_NEAR(expected, RefWorstSingleCut(*f.model, x, {link}), 1e-10);
    }
  }
  // A reply given: its value, nothing recomputed.
  FollowerResponse reply;
  reply.value = 0.125;
  EXPECT_EQ(designer.ValueAt(MasState(moved), &reply), 0.125);
}

// An operator handed a cut of a link the state protects (e.g. a warm start
// kept from before the designer hardened it) does not anticipate it: its
// program is the one without that cut, to the bit.
TEST(Designer, OperatorsDoNotAnticipateCutsOfHardenedLinks) {
  const Fixture f;
  const DesignerPlayer designer = f.Designer(1);
  MasState s(f.model->initial_positions());
  const auto actions = f.exact->Actions(s);  // before hardening: every single cut
  const int hardened = dynamic_cast<const LinkCut&>(*f.exact->BestResponse(s).action).links()[0];
  designer.ProtectionMove({hardened})->ApplyTo(s);
  std::vector<std::shared_ptr<const Action>> possible;
  for (const auto& a : actions)
    if (dynamic_cast<const LinkCut&>(*a).links()[0] != hardened) possible.push_back(a);
  ASSERT_EQ(possible.size(), actions.size() - 1);
  CsdpSolver solver{CsdpOptions{}};
  OperatorPlayer with_all(f.model, {2, 3, 4, 5, 6, 7}, 0.2, Formulation::kLinearized);
  OperatorPlayer with_possible(f.model, {2, 3, 4, 5, 6, 7}, 0.2, Formulation::kLinearized);
  const Response a = with_all.BestResponse(s, actions, solver);
  const Response b = with_possible.BestResponse(s, possible, solver);
  ASSERT_TRUE(IsUsable(a.solve.status) && IsUsable(b.solve.status));
  EXPECT_EQ(a.details["attack_blocks"], b.details["attack_blocks"]);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.move->ToJson(), b.move->ToJson());
  EXPECT_EQ(b.details["attack_blocks"].get<size_t>(), possible.size());
}

TEST(Designer, WithoutASubgameItStaysAndReportsItsValue) {
  const Fixture f;
  DesignerPlayer designer = f.Designer(1);
  MasState s(f.model->initial_positions());
  designer.ProtectionMove({0})->ApplyTo(s);
  struct NoSolver : Solver {
    ProgramClass Family() const override { return ProgramClass::kConic; }
  };
  NoSolver solver;
  const Response r = designer.BestResponse(s, {}, solver);
  EXPECT_TRUE(!r.move || r.move->Size() == 0.0);
  EXPECT_EQ(r.value, designer.ValueAt(s, nullptr));
  EXPECT_TRUE(IsUsable(r.solve.status));
  EXPECT_FALSE(designer.Properties().anticipates_action_sets);
}

TEST(Designer, OnlyAPlayerControllingTheProtectedLinksChangesThem) {
  const Fixture f;
  const DesignerPlayer designer = f.Designer(1);
  EXPECT_EQ(designer.Controls(), std::vector<std::string>{"protected-links"});
  for (const std::string& id : f.model->robot_ids()) EXPECT_NE(id, "protected-links");
  const MasState s(f.model->initial_positions());
  const auto protect = designer.ProtectionMove({2});
  const Json config = Json::object();
  EXPECT_EQ(f.game->MoveViolation(s, *protect, config, designer.Controls()), "");
  const std::string refused = f.game->MoveViolation(s, *protect, config, {"uav.1", "uav.2"});
  EXPECT_NE(refused.find("protected"), std::string::npos) << refused;
  // And the designer moves no robot.
  const Displacement step({0}, Eigen::RowVector3d(0.1, 0.0, 0.0), {"uav.1"});
  EXPECT_NE(f.game->MoveViolation(s, step, config, designer.Controls()), "");
}

TEST(Designer, TheRecordOfAStateNamesHardenedLinksOnlyWhenThereAreSome) {
  const Fixture f;
  MasState s(f.model->initial_positions());
  EXPECT_FALSE(f.game->Describe(s).contains("hardened"));  // records without a designer unchanged
  s.hardened() = {1, 12};
  const Json record = f.game->Describe(s);
  ASSERT_TRUE(record.contains("hardened"));
  EXPECT_EQ(record["hardened"], Json::parse(R"([["ugv.1", "ugv.2"], ["uav.1", "ugv.5"]])"));
  const auto restored = f.game->RestoreState(record, "steps[1]");
  EXPECT_EQ(AsMas(*restored).hardened(), s.hardened());
  EXPECT_EQ(restored->DistanceTo(s), 0.0);
}

}  // namespace
}  // namespace gig::mas
