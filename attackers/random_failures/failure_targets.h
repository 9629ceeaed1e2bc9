// What may fail under `random-failures`: the links of a target set, as a
// jammer's (`targets`: all | cross-layer | in-layer | [[id, id], ...];
// protected links never fail), or the robots of some layers (`layers`) but
// not those listed in `protected_robots`.
//
// At a state only items still there are candidates: a link already removed
// (jammed, of a lost robot) or of weight 0, a robot already lost, is not one
// (its failure would change nothing, or is not possible).
#pragma once

#include <string>
#include <vector>

#include "gig/mas/model.h"
#include "gig/mas/network.h"
#include "gig/params.h"
#include "target_set.h"

namespace gig::mas {

enum class FailingItems { kLinks, kRobots };

struct FailureTargets {
  FailingItems of = FailingItems::kLinks;
  TargetSpec links;                  // of links: the jammers' target set
  std::vector<bool> robot_may_fail;  // of robots: per model robot

  // The items that may fail in `network` (model link or robot indices), ascending.
  std::vector<int> Candidates(const Model& model, const NetworkOf& network) const;
  // The most there can be at any state (what decides `exact`).
  int MostCandidates(const Model& model) const;
  // "links (all)", "robots (layers uav, ugv; 1 protected)": for messages.
  std::string Describe(const Model& model) const;
};

// `of`, `targets`, `layers`, `protected_robots` (docs/config.md).
void AddFailureTargetParams(Schema& schema);
// Errors name the key: `targets` with of: robots, `layers` or
// `protected_robots` with of: links, an unknown layer or robot id, a robot
// listed twice.
FailureTargets ParseFailureTargets(const Params& params, const Model& model);

}  // namespace gig::mas
