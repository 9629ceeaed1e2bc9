// The team rule: the coalition acts as one attacker, and its best response
// is the joint worst case for the leader, the union of one action per member
// that leaves the least λ₂, found by enumerating the product of the members'
// action sets (no pruning). Each distinct union is valued once, by λ₂ of the
// network that remains after it (ValueOf: its links cut, its robots removed).
// Ties (equal λ₂ to 1e-12 relative) go to the first joint action in the
// product's order (joint_cut.h).
#pragma once

#include "joint_cut.h"

namespace gig::mas {

JointOutcome TeamWorstCase(const Model& model, const std::vector<CoalitionMember>& members,
                           const State& state);

// The distinct unions of the product, in the order they first occur: the
// joint action set a leader anticipates.
std::vector<Attack> DistinctJointAttacks(const std::vector<CoalitionMember>& members,
                                         const State& state);

}  // namespace gig::mas
