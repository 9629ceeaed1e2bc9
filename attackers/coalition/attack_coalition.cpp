#include "attack_coalition.h"

#include <algorithm>

#include "gig/error.h"
#include "gig/mas/attack.h"
#include "nash_rule.h"
#include "team_rule.h"

namespace gig::mas {
namespace {

// The most joint actions a coalition enumerates at the start (its product of
// action sets); beyond, the enumeration of every response would take hours.
constexpr double kMaxJointActions = 1e6;

const char* ToString(CoalitionRule rule) { return rule == CoalitionRule::kTeam ? "team" : "nash"; }

}  // namespace

AttackCoalition::AttackCoalition(std::shared_ptr<const Model> model, CoalitionRule rule,
                                 std::vector<CoalitionMember> members, int max_rounds)
    : model_(std::move(model)), rule_(rule), members_(std::move(members)), max_rounds_(max_rounds) {}

FollowerProperties AttackCoalition::Properties() const {
  FollowerProperties p = Attacker::Properties();
  p.exact = rule_ == CoalitionRule::kTeam;
  bool links = false, robots = false;
  for (const CoalitionMember& m : members_) {
    p.exact = p.exact && m.properties.exact;
    links = links || DeclaresItem(m.properties.action, kLinksItem);
    robots = robots || DeclaresItem(m.properties.action, kRobotsItem);
  }
  // Its joint actions hold what its members' hold, valued as theirs are.
  p.action = AttackDeclaration(links, robots);
  return p;
}

AttackResponse AttackCoalition::BestResponse(const State& state) const {
  const JointOutcome team = TeamWorstCase(*model_, members_, state);
  const JointOutcome nash = BestResponseDynamics(*model_, members_, state, max_rounds_);
  const JointOutcome& chosen = rule_ == CoalitionRule::kTeam ? team : nash;
  AttackResponse r;
  r.action = MakeAction(*model_, chosen.joint);
  r.value = chosen.value;
  r.details = Details(state, team, nash);
  r.evaluations = r.details["eigen_solves"].get<long>();
  return r;
}

Json AttackCoalition::Details(const State& state, const JointOutcome& team,
                              const JointOutcome& nash) const {
  const JointOutcome& chosen = rule_ == CoalitionRule::kTeam ? team : nash;
  Json d = Json::object();
  d["rule"] = ToString(rule_);
  d["team_value"] = team.value;
  d["nash_value"] = nash.value;
  Json members = Json::array(), team_actions = Json::array(), nash_actions = Json::array();
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Attack& part = chosen.parts[i];
    const double alone = members_[i].evaluation->ValueAfter(state, *MakeAction(*model_, part));
    members.push_back(Json{{"plugin", members_[i].plugin},
                           {"action", DescribeAttack(*model_, part)},
                           {"value", alone}});
    team_actions.push_back(DescribeAttack(*model_, team.parts[i]));
    nash_actions.push_back(DescribeAttack(*model_, nash.parts[i]));
  }
  d["members"] = members;
  d["team_actions"] = team_actions;
  d["nash_actions"] = nash_actions;
  d["joint_actions"] = team.joint_actions;
  d["nash_rounds"] = nash.rounds;
  d["nash_converged"] = nash.converged;
  if (!nash.converged)
    d["warning"] = "best-response dynamics did not settle in max_rounds = " +
                   std::to_string(max_rounds_) + " rounds: nash_value is where they stopped, "
                   "not an equilibrium";
  d["eigen_solves"] = team.evaluations + nash.evaluations + static_cast<long>(members_.size());
  return d;
}

std::vector<std::shared_ptr<const Action>> AttackCoalition::Actions(const State& state) const {
  std::vector<std::shared_ptr<const Action>> out;
  for (const Attack& joint : DistinctJointAttacks(members_, state))
    out.push_back(MakeAction(*model_, joint));
  return out;
}

double AttackCoalition::ValueAfter(const State& state, const Action& action) const {
  return ValueOf(*model_, state, AttackOf(&action, "attack-coalition"));
}

MemoryPlan AttackCoalition::PlannedMemory() const {
  MemoryPlan plan;
  for (const CoalitionMember& m : members_)
    if (const auto* e = dynamic_cast<const MemoryEstimate*>(m.follower.get())) {
      const MemoryPlan own = e->PlannedMemory();
      plan.insert(plan.end(), own.begin(), own.end());
    }
  // Each joint action listed: a LinkCut, its links and their description.
  plan.push_back(MemoryItem{start_joint_actions_ * (128.0 + 160.0 * start_joint_links_),
                            "for the coalition's " + std::to_string(static_cast<long>(
                                                         start_joint_actions_)) +
                                " joint actions",
                            true});
  return plan;
}

Schema AttackCoalition::ParamSchema() {
  Schema s;
  s.Enum("rule", {"team", "nash"},
         "team = the joint worst case over the product of the members' actions; nash = where "
         "the members' best-response dynamics end")
      .Default("team");
  s.Any("attackers",
        "the members, at least two attackers, each a follower section: "
        "[{plugin: jamming-exact, budget: 1}, {plugin: jamming-exact, targets: cross-layer}]")
      .Required();
  s.Int("max_rounds",
        "nash: the most rounds of the members' best responses (the first makes their first "
        "answers); not settling by then is reported in the details")
      .Default(20)
      .Min(2);
  return s;
}

std::unique_ptr<PluginObject> AttackCoalition::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "attack-coalition");
  std::vector<CoalitionMember> members = MakeMembers(ctx, "attackers");
  const CoalitionRule rule =
      ctx.params.GetString("rule") == "nash" ? CoalitionRule::kNash : CoalitionRule::kTeam;
  auto made = std::make_unique<AttackCoalition>(game.shared_model(), rule, std::move(members),
                                                ctx.params.GetInt("max_rounds"));
  const std::unique_ptr<State> start = game.InitialState();
  const std::vector<std::vector<Attack>> sets = MemberActionAttacks(made->members_, *start);
  made->start_joint_actions_ = JointActionCount(sets);
  for (const auto& attacks : sets) {
    std::size_t longest = 0;
    for (const Attack& a : attacks) longest = std::max(longest, a.links.size() + a.robots.size());
    made->start_joint_links_ += static_cast<double>(longest);
  }
  if (made->start_joint_actions_ > kMaxJointActions)
    throw ctx.params.Error("attackers",
                           "the product of the members' action sets has " +
                               std::to_string(static_cast<long long>(made->start_joint_actions_)) +
                               " joint actions at the start, more than the 1000000 the coalition "
                               "enumerates; lower a member's budget or narrow its targets");
  return made;
}

}  // namespace gig::mas
