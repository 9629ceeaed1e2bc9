// A leader's optimal mixed commitment over followers who then play a Nash
// game among themselves, the optimistic single-leader–multi-follower
// equilibrium restricted to the followers' pure equilibria
// (gig/finite/pure_equilibria.h; Basilico, Coniglio & Gatti 2016). By the
// multiple-LPs method (Conitzer & Sandholm 2006, one LP per pure profile s
// of the followers instead of per reply): with L(i, s), F_f(i, s) the
// leader's and follower f's expected payoffs when the leader plays i, the
// followers s and every other player its current mixed strategy,
//     maximise  Σᵢ xᵢ L(i, s)
//     s.t.      Σᵢ xᵢ (F_f(i, s with f playing a) − F_f(i, s)) ≤ 0
//                                         for every follower f, every a ≠ s_f
//               x ≥ 0,  Σᵢ xᵢ = 1.
// The LP for s is feasible exactly when some commitment makes s a pure
// equilibrium of the followers' induced game; the weak inequalities break
// the followers' ties in the leader's favour (optimistic). The commitment is
// the best feasible LP, LPs within the tie tolerance of the leader's payoff
// range of the best counting as equal and the lexicographically first
// profile among them taken. A commitment under which the followers have no
// pure equilibrium is feasible for no LP: it is never chosen.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/convex_program.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/normal_form.h"
#include "gig/finite/stackelberg_commitment.h"
#include "gig/solver.h"

namespace gig::finite {

// Who commits and who follows: player indices of the game, all distinct.
struct FollowersRoles {
  int leader = 0;
  std::vector<int> followers;
};

// The LP for the followers' pure profile `s` (one action per follower), in
// the payoffs divided by each player's payoff range (gig/finite/best_reply.h),
// which changes no optimiser; its objective is therefore not L's value.
ConvexProgram FollowersProfileProgram(const NormalFormGame& game, const MixedProfile& profile,
                                      const FollowersRoles& roles, const std::vector<int>& s);

struct FollowersProfileLp {
  std::vector<int> profile;  // the followers' actions, one per follower
  FollowerReplyLp lp;        // status, solver record; x and L's value when usable
  bool equilibrium = false;  // usable and s is an equilibrium among the followers at x
};

struct FollowersCommitment {
  Eigen::VectorXd leader_strategy;   // empty: no LP gave one
  std::vector<int> followers_profile;
  double leader_value = 0.0;         // the leader's expected payoff at (x, s)
  std::vector<FollowersProfileLp> lps;  // one per pure profile, lexicographic order
};

// Every profile's LP solved with `solver`, every status recorded and none
// thrown (the caller decides; gig/finite/stackelberg_commitment.h:
// RecordReplyLp). An LP counts only when usable and when s is then an
// equilibrium among the followers at its x (to the tie tolerance).
FollowersCommitment SolveFollowersCommitmentLps(const NormalFormGame& game,
                                                const MixedProfile& profile,
                                                const FollowersRoles& roles, ConicSolver& solver);

}  // namespace gig::finite
