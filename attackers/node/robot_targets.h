// Which robots an attacker may remove:
//   layers: [name, ...]          only robots of these layers (default: every layer)
//   robots: all | none | [id, ...]  only these robots (default all)
//   protected_robots: [id, ...]  never these (hardened, guarded)
// Errors name the key path and line: an unknown layer or robot id, a robot
// listed in `robots` outside `layers`, a robot both listed and protected.
#pragma once

#include <vector>

#include "gig/mas/model.h"
#include "gig/params.h"

namespace gig::mas {

struct RobotTargets {
  std::vector<bool> allowed;  // per model robot: in the selection, not protected
  std::vector<int> protected_robots;  // ascending
  // The allowed robots among `present` (ascending), i.e. still in the network.
  std::vector<int> Candidates(const std::vector<int>& present) const;
  int count() const;
};

void AddRobotTargetParams(Schema& schema);
RobotTargets ParseRobotTargets(const Params& params, const Model& model);

}  // namespace gig::mas
