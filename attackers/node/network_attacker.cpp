#include "network_attacker.h"

#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/mas/memory_plan.h"

namespace gig::mas {

NetworkAttacker::NetworkAttacker(std::shared_ptr<const Model> model, RobotTargets robots, bool links,
                                 std::string plugin)
    : model_(std::move(model)), robots_(std::move(robots)), links_(links), plugin_(std::move(plugin)) {}

FollowerProperties NetworkAttacker::Properties() const {
  FollowerProperties p = Attacker::Properties();
  p.action = AttackDeclaration(links_, true);
  return p;
}

MemoryPlan NetworkAttacker::PlannedMemory() const {
  return JammingMemory(SizeOf(*model_), SpectraHeldAtOnce());
}

AttackGraph NetworkAttacker::GraphOf(const NetworkOf& net) const {
  AttackGraph g;
  g.num_robots = model_->num_robots();
  g.links = &model_->links();
  g.weights = net.weights;
  g.present = net.alive;
  g.robot_candidates = robots_.Candidates(net.alive);
  return g;
}

std::shared_ptr<const NetworkAttack> NetworkAttacker::MakeAttack(const AttackSet& attack) const {
  Json d = Json::object();
  if (links_) {
    Json links = Json::array();
    for (int k : attack.links) {
      const Link& l = model_->links()[static_cast<std::size_t>(k)];
      links.push_back({model_->robot_ids()[static_cast<std::size_t>(l.i)],
                       model_->robot_ids()[static_cast<std::size_t>(l.j)]});
    }
    d["links"] = links;
  }
  Json robots = Json::array();
  for (int r : attack.robots) robots.push_back(model_->robot_ids()[static_cast<std::size_t>(r)]);
  d["robots"] = robots;
  return std::make_shared<NetworkAttack>(attack.links, attack.robots, d);
}

double NetworkAttacker::ValueAfter(const State& state, const Action& action) const {
  const auto* attack = dynamic_cast<const NetworkAttack*>(&action);
  if (!attack) throw Error(plugin_ + " can evaluate only network attacks (links and robots)");
  return Lambda2AfterAttack(*model_, StateNetwork(*model_, AsMas(state)), attack->links(),
                            attack->robots());
}

AttackResponse NetworkAttacker::Respond(const NetworkOf& net, const AttackSet& attack,
                                        long eigen_solves, Json details) const {
  AttackResponse r;
  r.action = MakeAttack(attack);
  r.value = Lambda2AfterAttack(*model_, net, attack.links, attack.robots);
  r.evaluations = eigen_solves + 1;
  r.details = std::move(details);
  r.details["eigen_solves"] = r.evaluations;
  return r;
}

Error NetworkAttacker::TooManyActions(long count) const {
  return Error(plugin_ + ": " + (count == std::numeric_limits<long>::max() ? std::string("too many")
                                                                           : std::to_string(count)) +
               " actions to list (at most " + std::to_string(kMaxListedAttacks) +
               "); anticipate it with `anticipation: scenarios` (its best responses) instead");
}

}  // namespace gig::mas
