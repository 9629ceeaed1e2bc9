// The nonlinear program of a firm's best response (solved by an NLP solver),
// every cost cᵢ below being the firm's unit cost under the state's tax, cᵢ + t:
//
//   alone:      maximise (a − b(R + qᵢ) − cᵢ) qᵢ           over qᵢ ≥ 0,
//               R the others' total, held fixed;
//   as leader:  maximise (a − b(R₋ + qᵢ + q_F) − cᵢ) qᵢ    over qᵢ, q_F ≥ 0,
//               R₋ the total of the firms other than i and its follower F,
//               with F's best response q_F = max(0, (a − c_F − b(R₋ + qᵢ))/(2b))
//               embedded, one branch of the max per program:
//     kFollowerProduces: a − c_F − b(R₋ + qᵢ) − 2b q_F = 0  (F's first-order condition)
//     kFollowerOut:      q_F = 0 and a − c_F − b(R₋ + qᵢ) ≤ 0 (F's margin at 0 ≤ 0:
//                        the leader deters F's entry).
//               The leader's best response is the better of the two optima.
// Variables: x₀ = qᵢ, x₁ = q_F. Gradients and Hessians exact; the program is
// stated as a minimisation of −profit.
#pragma once

#include "gig/markets/market.h"
#include "gig/nonlinear_program.h"

namespace gig::markets {

enum class FollowerBranch { kFollowerProduces, kFollowerOut };

NonlinearProgram FirmProgram(const MarketModel& model, const MarketState& state, int firm,
                             int follower = -1,
                             FollowerBranch branch = FollowerBranch::kFollowerProduces);

}  // namespace gig::markets
