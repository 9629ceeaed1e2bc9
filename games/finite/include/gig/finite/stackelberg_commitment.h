// The strong Stackelberg equilibrium of a bimatrix game: the leader (row
// player, payoffs A) commits to a mixed strategy x, the follower (column
// player, payoffs B) sees x and plays a best reply, breaking ties in the
// leader's favour. By the multiple-LPs method (Conitzer & Sandholm,
// "Computing the optimal strategy to commit to", EC 2006): for each follower
// reply j,
//     maximise  Σᵢ xᵢ A(i, j)
//     s.t.      Σᵢ xᵢ (B(i, j') − B(i, j)) ≤ 0   for every j' ≠ j   (j is a best reply)
//               x ≥ 0,  Σᵢ xᵢ = 1,
// and the best of the feasible LPs is the commitment. The weak inequalities
// are the tie-breaking in the leader's favour. Each LP is a gig::ConvexProgram
// solved by whichever gig::Solver the caller passes (any conic solver).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gig/convex_program.h"
#include "gig/solver.h"

namespace gig::finite {

// The LP for follower reply j (above). The payoffs are first mapped to
// [½, 1] (gig/finite/best_response_polytope.h: PositiveUnitPayoffs), which
// changes no optimiser and keeps the solver's numbers of one size; its
// objective is therefore not A's value (StrongStackelberg reports that).
ConvexProgram FollowerReplyProgram(const Eigen::MatrixXd& leader_payoffs,
                                   const Eigen::MatrixXd& follower_payoffs, int reply);

// One LP's outcome.
struct FollowerReplyLp {
  int reply = 0;
  SolveStatus status = SolveStatus::kFailed;  // kInfeasible: j is never a best reply
  int solver_code = -1;
  std::string solver_message;
  Eigen::VectorXd leader_strategy;  // the LP's x as probabilities (empty unless usable)
  double leader_value = 0.0;        // xᵀA e_j in the original payoffs (usable only)
  double max_violation = 0.0;       // of the LP's constraints at the solver's x
  bool polished = false;            // x was moved onto the optimal face (gig/finite/lp_polish.h)
  int iterations = 0;               // the solver's
  double seconds = 0.0;
};

struct StackelbergCommitment {
  Eigen::VectorXd leader_strategy;
  int follower_reply = -1;
  double leader_value = 0.0;    // xᵀA e_j
  double follower_value = 0.0;  // xᵀB e_j
  std::vector<FollowerReplyLp> lps;  // one per follower reply, in order
};

// Solves one reply's LP with `solver` and records status, solver code and
// message, work (iterations, seconds) and, when usable, the constraint
// violation in lp; a usable solution is polished (gig/finite/lp_polish.h)
// before it is returned. Never throws on a status: the caller decides.
SolveResult RecordReplyLp(const ConvexProgram& program, ConicSolver& solver, FollowerReplyLp& lp);

// RecordReplyLp, then: a status other than usable or infeasible throws
// gig::Error "<what>: ... status ...".
// Shared by every multiple-LPs commitment (security games too).
SolveResult SolveReplyLp(const ConvexProgram& program, ConicSolver& solver, const std::string& what,
                         FollowerReplyLp& lp);

// The n LPs solved with `solver`, every status recorded in lps and nothing
// thrown for one: follower_reply is −1 when no LP was usable. What a caller
// that reports statuses itself uses (the finite-player plugin).
StackelbergCommitment SolveCommitmentLps(const Eigen::MatrixXd& leader_payoffs,
                                         const Eigen::MatrixXd& follower_payoffs,
                                         ConicSolver& solver);

// SolveCommitmentLps, checked: a status other than usable or infeasible
// (failed, unbounded, iteration limit) throws gig::Error naming the reply and
// the status: a commitment computed without one of the LPs could be wrong.
// All LPs infeasible (impossible in exact arithmetic) also throws.
StackelbergCommitment StrongStackelberg(const Eigen::MatrixXd& leader_payoffs,
                                        const Eigen::MatrixXd& follower_payoffs, ConicSolver& solver);

}  // namespace gig::finite
