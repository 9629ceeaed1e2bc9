// What each attacked item costs a cost-budget attacker (`costs:`):
//   per_link     a link in a layer (default 1)
//   cross_layer  a link between layers (default: per_link)
//   per_length   added per unit of the link's length at the state's positions
//                (default 0; with per_link 0 a link costs its length times this)
//   per_robot    a robot (default 1)
// Every cost is a finite number ≥ 0 (the schema refuses others, naming the key
// path); an item may not cost 0 (the attacker could take every such item),
// which is refused at creation, naming the key.
#pragma once

#include <string>

#include "gig/mas/model.h"
#include "gig/params.h"

namespace gig::mas {

struct AttackCosts {
  double per_link = 1.0;
  double cross_layer = 1.0;
  double per_length = 0.0;
  double per_robot = 1.0;
  double Link(const mas::Link& link, double length) const {
    return (link.kind == LinkKind::kCrossLayer ? cross_layer : per_link) + per_length * length;
  }
};

void AddCostParams(Schema& schema);
// `links` / `robots`: whether the attacker takes that kind of item (a kind
// it never takes may cost 0).
AttackCosts ParseCosts(const Params& params, bool links, bool robots);

}  // namespace gig::mas
