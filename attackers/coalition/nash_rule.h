// The Nash rule: the members act on their own, each best-responding to the
// others' attacks. Best-response dynamics from no attacks: in member order,
// each member answers (its own BestResponse) a copy of the state in which the
// others' current attacks are already done (their links jammed,
// MasState::jammed; their robots lost, MasState::failed), and takes its
// answer only when that lowers λ₂ below what its current attack leaves there by
// more than 1e-10 relative (so ties never cycle); a round in which no member
// changes ends the dynamics at a pure Nash equilibrium of the members' game
// (every member minimises the same λ₂, so each change lowers it: the
// dynamics end, unless `max_rounds` comes first, which the outcome reports
// as not converged). With exact members no member can then lower λ₂ by
// changing its own attack alone.
#pragma once

#include "joint_cut.h"

namespace gig::mas {

// A change must lower λ₂ by more than this, relative to max(1, |λ₂|).
inline constexpr double kNashImprovement = 1e-10;

JointOutcome BestResponseDynamics(const Model& model, const std::vector<CoalitionMember>& members,
                                  const State& state, int max_rounds);

}  // namespace gig::mas
