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
#include "gig/mas/network.h"
#include "jamming_exact.h"
#include "nash_rule.h"
#include "team_rule.h"

namespace gig::mas {
namespace {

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

TEST(CoalitionRules, TheProductIsEnumeratedInOrderLastMemberFastest) {
  std::vector<std::vector<Cut>> sets = {{{1}, {2}}, {{3}}, {{4}, {5}, {6}}};
  std::vector<std::vector<Cut>> seen;
  ForEachJointAction(sets, [&](const std::vector<Cut>& parts) { seen.push_back(parts); });
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_EQ(JointActionCount(sets), 6.0);
  EXPECT_EQ(seen[0], (std::vector<Cut>{{1}, {3}, {4}}));
  EXPECT_EQ(seen[1], (std::vector<Cut>{{1}, {3}, {5}}));
  EXPECT_EQ(seen[3], (std::vector<Cut>{{2}, {3}, {4}}));
  EXPECT_EQ(seen[5], (std::vector<Cut>{{2}, {3}, {6}}));
  sets[1].clear();
  int visits = 0;
  ForEachJointAction(sets, [&](const std::vector<Cut>&) { ++visits; });
  EXPECT_EQ(visits, 0);
  EXPECT_EQ(UnionOf({{5, 1}, {1, 3}, {}}), (Cut{1, 3, 5}));
}

TEST(CoalitionRules, TeamIsTheLeastLambda2OverEveryTripleOfCuts) {
  Case1 c;
  double brute = std::numeric_limits<double>::infinity();
  std::set<Cut> unions;
  for (int a : c.targets[0])
    for (int b : c.targets[1])
      for (int d : c.targets[2]) {
        const Cut u = UnionOf({{a}, {b}, {d}});
        unions.insert(u);
        brute = std::min(brute, RefLambda2Without(*c.model, c.state, u));
      }
  const JointOutcome team = TeamWorstCase(*c.model, c.members, c.state);
  EXPECT_NEAR(team.value, brute, Tolerance(brute));
  EXPECT_NEAR(RefLambda2Without(*c.model, c.state, team.links), team.value, Tolerance(brute));
  EXPECT_EQ(team.links, UnionOf(team.parts));
  EXPECT_EQ(team.joint_actions, static_cast<long>(unions.size()));
  const std::vector<Cut> listed = DistinctJointCuts(c.members, c.state);
  EXPECT_EQ(std::set<Cut>(listed.begin(), listed.end()), unions);
  EXPECT_EQ(listed.size(), unions.size());  // each union once
}

TEST(CoalitionRules, AtTheNashOutcomeNoMemberGainsByAnyCutOfItsOwn) {
  Case1 c;
  const JointOutcome nash = BestResponseDynamics(*c.model, c.members, c.state, 20);
  ASSERT_TRUE(nash.converged);
  EXPECT_GE(nash.rounds, 2);
  EXPECT_NEAR(RefLambda2Without(*c.model, c.state, nash.links), nash.value, Tolerance(nash.value));
  for (std::size_t i = 0; i < c.members.size(); ++i)
    for (int k : c.targets[i]) {
      std::vector<Cut> parts = nash.parts;
      parts[i] = {k};
      EXPECT_GE(RefLambda2Without(*c.model, c.state, UnionOf(parts)), nash.value - Tolerance(nash.value))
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
  EXPECT_NEAR(RefLambda2Without(*c.model, c.state, nash.links), nash.value, Tolerance(nash.value));
  const AttackCoalition coalition(c.model, CoalitionRule::kNash, c.members, 5);
  const AttackResponse r = coalition.BestResponse(c.state);
  EXPECT_EQ(r.details["nash_converged"], false);
  EXPECT_TRUE(r.details.contains("warning"));
  EXPECT_FALSE(coalition.Properties().exact);
  const AttackCoalition team(c.model, CoalitionRule::kTeam, Case1().members, 5);
  EXPECT_TRUE(team.Properties().exact);
  EXPECT_EQ(team.BestResponse(c.state).details["nash_converged"], true);
}

}  // namespace
}  // namespace gig::mas
