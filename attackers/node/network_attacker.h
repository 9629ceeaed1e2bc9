// What the robot and cost attackers share: the state's network as an
// AttackGraph (realised cuts and lost robots gone, the state's protected
// links never cut, protected robots never removed), their actions as
// NetworkAttacks described by robot ids ({"robots": [...]}, and for links
// "links": [[id, id], ...] as jamming's cuts), and the value of an action:
// λ₂ of the remaining network (gig::mas::Lambda2AfterAttack), as declared.
#pragma once

#include <memory>
#include <string>

#include "attack_graph.h"
#include "gig/attacker.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"
#include "robot_targets.h"

namespace gig::mas {

// Actions() lists at most this many actions; beyond, it refuses (anticipate
// such an attacker by scenario generation instead).
inline constexpr long kMaxListedAttacks = 200000;

class NetworkAttacker : public Attacker, public ActionEvaluation, public MemoryEstimate {
 public:
  NetworkAttacker(std::shared_ptr<const Model> model, RobotTargets robots, bool links,
                  std::string plugin);

  FollowerProperties Properties() const override;
  double ValueAfter(const State& state, const Action& action) const override;
  MemoryPlan PlannedMemory() const override;

  const Model& model() const { return *model_; }
  const RobotTargets& robot_targets() const { return robots_; }

 protected:
  // The state's network; robot candidates filled, link candidates left empty.
  AttackGraph GraphOf(const NetworkOf& net) const;
  std::shared_ptr<const NetworkAttack> MakeAttack(const AttackSet& attack) const;
  // The response: the attack, its value under the declared rule (recomputed
  // from the state's network) and the search figures.
  AttackResponse Respond(const NetworkOf& net, const AttackSet& attack, long eigen_solves,
                         Json details) const;
  // The error when an action list would exceed kMaxListedAttacks.
  Error TooManyActions(long count) const;
  virtual int SpectraHeldAtOnce() const { return 2; }
  const std::string& plugin() const { return plugin_; }

 private:
  std::shared_ptr<const Model> model_;
  RobotTargets robots_;
  bool links_;
  std::string plugin_;
};

}  // namespace gig::mas
