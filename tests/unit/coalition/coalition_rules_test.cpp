// The coalition's rules (attackers/coalition) on the paper's case 1 with three
// exact jammers (any link, cross-layer links, in-layer links; ψ = 1 each),
// against an own brute force (own Laplacian and λ₂, test_models.h): the
// team's worst case over the whole product, the Nash outcome's equilibrium
// property, the product's order, and dynamics that never settle reported as
// such.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "../mas/test_models.h"
#include "attack_coalition.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"
#include "jamming_exact.h"
#include "nash_rule.h"
#include "team_rule.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

using testing::RefLambda2;
using testing::RefLaplacian;

double RefLambda2Without(const Model& m, const MasState& s, const Cut& cut) {
  const Eigen::VectorXd w = LinkWeights(m, s.positions());
  std::vector<std::pair<int, int>> edges;
  std::vector<double> weights;
  for (std::size_t k = 0; k < m.links().size(); ++k) {
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    edges.emplace_back(m.links()[k].i, m.links()[k].j);
    weights.push_back(w(static_cast<Eigen::Index>(k)));
  }
  return RefLambda2(RefLaplacian(m.num_robots(), edges, weights));
}

std::vector<int> LinksOfKind(const Model& m, int kind) {  // 0 all, 1 cross, 2 in-layer
  std::vector<int> out;
  for (std::size_t k = 0; k < m.links().size(); ++k) {
    const Link& l = m.links()[k];
    if (l.is_protected) continue;
    if (kind == 1 && l.kind != LinkKind::kCrossLayer) continue;
    if (kind == 2 && l.kind != LinkKind::kInLayer) continue;
    out.push_back(static_cast<int>(k));
  }
  return out;
}

CoalitionMember Member(std::shared_ptr<Attacker> a, const std::string& name) {
  const FollowerNode node = ComposeFollower(a, name);
  return CoalitionMember{name, a, node.properties, node.action_set, node.evaluation};
}

struct Case1 {
  std::shared_ptr<const Model> model = testing::MakeCase1Model();
  MasState state{model->initial_positions()};
  std::vector<CoalitionMember> members;
  std::vector<std::vector<int>> targets;  // each member's, ψ = 1
  Case1() {
    const TargetSet sets[3] = {TargetSet::kAll, TargetSet::kCrossLayer, TargetSet::kInLayer};
    for (int i = 0; i < 3; ++i) {
      members.push_back(Member(std::make_shared<ExactJammer>(model, 1, TargetSpec(sets[i])),
                               "jamming-exact"));
      targets.push_back(LinksOfKind(*model, i));
    }
  }
};

double Tolerance(double v) { return 1e-9 * std::max(1.0, std::abs(v)); }

Attack L(std::vector<int> links) { return Attack{std::move(links), {}}; }
std::vector<Attack> Ls(const std::vector<int>& one_link_each) {
  std::vector<Attack> out;
  for (int k : one_link_each) out.push_back(L({k}));
  return out;
}

TEST(CoalitionRules, TheProductIsEnumeratedInOrderLastMemberFastest) {
  std::vector<std::vector<Attack>> sets = {Ls({1, 2}), Ls({3}), Ls({4, 5, 6})};
  std::vector<std::vector<Attack>> seen;
  ForEachJointAction(sets, [&](const std::vector<Attack>& parts) { seen.push_back(parts); });
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_EQ(JointActionCount(sets), 6.0);
  EXPECT_EQ(seen[0], Ls({1, 3, 4}));
  EXPECT_EQ(seen[1], Ls({1, 3, 5}));
  EXPECT_EQ(seen[3], Ls({2, 3, 4}));
  EXPECT_EQ(seen[5], Ls({2, 3, 6}));
  sets[1].clear();
  int visits = 0;
  ForEachJointAction(sets, [&](const std::vector<Attack>&) { ++visits; });
  EXPECT_EQ(visits, 0);
  EXPECT_EQ(UnionOf({{5, 1}, {1, 3}, {}}), (Cut{1, 3, 5}));
  // Links and robots are joined apart, each ascending and once.
  const Attack joint = JointAttackOf({Attack{{5}, {2, 0}}, Attack{{1, 5}, {}}, Attack{{}, {2}}});
  EXPECT_EQ(joint.links, (Cut{1, 5}));
  EXPECT_EQ(joint.robots, (std::vector<int>{0, 2}));
}

TEST(CoalitionRules, TeamIsTheLeastLambda2OverEveryTripleOfCuts) {
  Case1 c;
  double brute = std::numeric_limits<double>::infinity();
  std::set<Attack> unions;
  for (int a : c.targets[0])
    for (int b : c.targets[1])
      for (int d : c.targets[2]) {
        const Cut u = UnionOf({{a}, {b}, {d}});
        unions.insert(L(u));
        brute = std::min(brute, RefLambda2Without(*c.model, c.state, u));
      }
  const JointOutcome team = TeamWorstCase(*c.model, c.members, c.state);
  EXPECT_NEAR(team.value, brute, Tolerance(brute));
  EXPECT_TRUE(team.joint.robots.empty());
  EXPECT_NEAR(RefLambda2Without(*c.model, c.state, team.joint.links), team.value, Tolerance(brute));
  EXPECT_EQ(team.joint, JointAttackOf(team.parts));
  EXPECT_EQ(team.joint_actions, static_cast<long>(unions.size()));
  const std::vector<Attack> listed = DistinctJointAttacks(c.members, c.state);
  EXPECT_EQ(std::set<Attack>(listed.begin(), listed.end()), unions);
  EXPECT_EQ(listed.size(), unions.size());  // each union once
}

TEST(CoalitionRules, AtTheNashOutcomeNoMemberGainsByAnyCutOfItsOwn) {
  Case1 c;
  const JointOutcome nash = BestResponseDynamics(*c.model, c.members, c.state, 20);
  ASSERT_TRUE(nash.converged);
  EXPECT_GE(nash.rounds, 2);
  EXPECT_NEAR(RefLambda2Without(*c.model, c.state, nash.joint.links), nash.value, Tolerance(nash.value));
  for (std::size_t i = 0; i < c.members.size(); ++i)
    for (int k : c.targets[i]) {
      std::vector<Attack> parts = nash.parts;
      parts[i] = L({k});
      EXPECT_GE(RefLambda2Without(*c.model, c.state, JointAttackOf(parts).links),
                nash.value - Tolerance(nash.value))
          << "member " << i << " gains by cutting link " << k;
    }
  const JointOutcome team = TeamWorstCase(*c.model, c.members, c.state);
  EXPECT_LE(team.value, nash.value + Tolerance(nash.value));
}

// A member that always claims to do better with another link: the dynamics
// never settle, and that is reported, not hidden.
class RestlessJammer : public ExactJammer {
 public:
  using ExactJammer::ExactJammer;
  AttackResponse BestResponse(const State& state) const override {
    AttackResponse r = ExactJammer::BestResponse(state);
    const std::vector<int> links = Targets(AsMas(state).positions());
    r.action = std::make_shared<LinkCut>(std::vector<int>{links[calls_++ % links.size()]}, Json());
    r.value = -1.0;  // a claim below anything its current cut leaves
    return r;
  }

 private:
  mutable std::size_t calls_ = 0;
};

TEST(CoalitionRules, DynamicsThatDoNotSettleAreReportedAsSuch) {
  Case1 c;
  c.members[1] = Member(std::make_shared<RestlessJammer>(c.model, 1, TargetSpec(TargetSet::kAll)),
                        "restless");
  const JointOutcome nash = BestResponseDynamics(*c.model, c.members, c.state, 5);
  EXPECT_FALSE(nash.converged);
  EXPECT_EQ(nash.rounds, 5);
  EXPECT_NEAR(RefLambda2Without(*c.model, c.state, nash.joint.links), nash.value, Tolerance(nash.value));
  const AttackCoalition coalition(c.model, CoalitionRule::kNash, c.members, 5);
  const AttackResponse r = coalition.BestResponse(c.state);
  EXPECT_EQ(r.details["nash_converged"], false);
  EXPECT_TRUE(r.details.contains("warning"));
  EXPECT_FALSE(coalition.Properties().exact);
  const AttackCoalition team(c.model, CoalitionRule::kTeam, Case1().members, 5);
  EXPECT_TRUE(team.Properties().exact);
  EXPECT_EQ(team.BestResponse(c.state).details["nash_converged"], true);
}

// A robot attacker for the coalition: removes one robot of `robots`, valued
// by the network that remains.
class OneRobotRemover : public Attacker, public ActionEvaluation {
 public:
  OneRobotRemover(std::shared_ptr<const Model> model, std::vector<int> robots)
      : model_(std::move(model)), robots_(std::move(robots)) {}
  FollowerProperties Properties() const override {
    FollowerProperties p = Attacker::Properties();
    p.action = AttackDeclaration(false, true);
    return p;
  }
  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override {
    std::vector<std::shared_ptr<const Action>> out;
    for (int r : robots_)
      if (!AsMas(state).failed().count(r))
        out.push_back(std::make_shared<NetworkAttack>(std::vector<int>{}, std::vector<int>{r},
                                                      Json{{"robots", {model_->robot_ids()[r]}}}));
    return out;
  }
  double ValueAfter(const State& state, const Action& action) const override {
    const auto& a = dynamic_cast<const NetworkAttack&>(action);
    return Lambda2AfterAttack(*model_, StateNetwork(*model_, AsMas(state)), a.links(), a.robots());
  }
  AttackResponse BestResponse(const State& state) const override {
    AttackResponse best;
    best.value = std::numeric_limits<double>::infinity();
    for (const auto& a : Actions(state))
      if (const double v = ValueAfter(state, *a); v < best.value) {
        best.value = v;
        best.action = a;
      }
    return best;
  }

 private:
  std::shared_ptr<const Model> model_;
  std::vector<int> robots_;
};

// λ₂ of the case's network without `cut` and without robot `gone`, from an
// own Laplacian over the robots that remain.
double RefLambda2After(const Model& m, const MasState& s, const Cut& cut, int gone) {
  const Eigen::VectorXd w = LinkWeights(m, s.positions());
  std::vector<std::pair<int, int>> edges;
  std::vector<double> weights;
  const auto renumbered = [&](int r) { return r < gone ? r : r - 1; };
  for (std::size_t k = 0; k < m.links().size(); ++k) {
    const Link& l = m.links()[k];
    if (l.i == gone || l.j == gone) continue;
    if (std::find(cut.begin(), cut.end(), static_cast<int>(k)) != cut.end()) continue;
    edges.emplace_back(renumbered(l.i), renumbered(l.j));
    weights.push_back(w(static_cast<Eigen::Index>(k)));
  }
  return RefLambda2(RefLaplacian(m.num_robots() - 1, edges, weights));
}

// A jammer (any link) and a robot attacker (any UGV) together: the team's
// worst case is the least over every (link, robot) pair of λ₂ of what
// remains; at the Nash outcome neither gains alone; the coalition declares
// links and robots and its actions remove robots.
TEST(CoalitionRules, AJammerAndARobotAttackerJoinLinksAndRobots) {
  Case1 c;
  const std::vector<int> ugvs = {2, 3, 4, 5, 6, 7};
  std::vector<CoalitionMember> members = {c.members[0]};
  members.push_back(Member(std::make_shared<OneRobotRemover>(c.model, ugvs), "robot-remover"));
  double brute = std::numeric_limits<double>::infinity();
  for (int k : c.targets[0])
    for (int r : ugvs) brute = std::min(brute, RefLambda2After(*c.model, c.state, {k}, r));
  const JointOutcome team = TeamWorstCase(*c.model, members, c.state);
  EXPECT_NEAR(team.value, brute, Tolerance(brute));
  ASSERT_EQ(team.joint.robots.size(), 1u);
  EXPECT_NEAR(RefLambda2After(*c.model, c.state, team.joint.links, team.joint.robots[0]), team.value,
              Tolerance(brute));

  const JointOutcome nash = BestResponseDynamics(*c.model, members, c.state, 20);
  ASSERT_TRUE(nash.converged);
  ASSERT_EQ(nash.joint.robots.size(), 1u);
  ASSERT_EQ(nash.joint.links.size(), 1u);
  EXPECT_NEAR(RefLambda2After(*c.model, c.state, nash.joint.links, nash.joint.robots[0]), nash.value,
              Tolerance(nash.value));
  for (int k : c.targets[0])  // the jammer alone
    EXPECT_GE(RefLambda2After(*c.model, c.state, {k}, nash.joint.robots[0]),
              nash.value - Tolerance(nash.value));
  for (int r : ugvs)  // the robot attacker alone
    EXPECT_GE(RefLambda2After(*c.model, c.state, nash.joint.links, r), nash.value - Tolerance(nash.value));
  EXPECT_LE(team.value, nash.value + Tolerance(nash.value));

  const AttackCoalition coalition(c.model, CoalitionRule::kTeam, members, 20);
  EXPECT_EQ(coalition.Properties().action.items, (std::vector<std::string>{"links", "robots"}));
  EXPECT_EQ(coalition.Properties().action.value_rule, kRemainingNetworkRule);
  const AttackResponse r = coalition.BestResponse(c.state);
  const auto* attack = dynamic_cast<const NetworkAttack*>(r.action.get());
  ASSERT_NE(attack, nullptr);
  EXPECT_EQ(attack->robots(), team.joint.robots);
  EXPECT_NEAR(coalition.ValueAfter(c.state, *attack), team.value, Tolerance(brute));
  EXPECT_EQ(r.details["team_actions"][1]["robots"][0], c.model->robot_ids()[team.joint.robots[0]]);
  EXPECT_EQ(coalition.Actions(c.state).size(), static_cast<std::size_t>(c.targets[0].size() * ugvs.size()));
}

}  // namespace
}  // namespace gig::mas
