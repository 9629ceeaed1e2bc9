#include "gig/finite/stackelberg_commitment.h"

#include <optional>
#include <string>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/lp_polish.h"
#include "gig/finite/normal_form.h"

namespace gig::finite {

ConvexProgram FollowerReplyProgram(const Eigen::MatrixXd& leader_payoffs,
                                   const Eigen::MatrixXd& follower_payoffs, int reply) {
  ValidateBimatrix(leader_payoffs, follower_payoffs, "Stackelberg commitment");
  const int m = static_cast<int>(leader_payoffs.rows());
  const int n = static_cast<int>(leader_payoffs.cols());
  if (reply < 0 || reply >= n)
    throw Error("Stackelberg commitment: the follower has no reply " + std::to_string(reply));
  const Eigen::MatrixXd a = PositiveUnitPayoffs(leader_payoffs);
  const Eigen::MatrixXd b = PositiveUnitPayoffs(follower_payoffs);
  ConvexProgram program(m);
  program.objective() = a.col(reply);
  for (int k = 0; k < n; ++k)
    if (k != reply) program.AddInequality((b.col(k) - b.col(reply)).transpose(), 0.0);
  for (int i = 0; i < m; ++i) program.AddInequality(-Eigen::RowVectorXd::Unit(m, i), 0.0);
  program.AddEquality(Eigen::RowVectorXd::Ones(m), 1.0);
  return program;
}

SolveResult RecordReplyLp(const ConvexProgram& program, ConicSolver& solver, FollowerReplyLp& lp) {
  SolveResult r = solver.Solve(program);
  lp.status = r.status;
  lp.solver_code = r.solver_code;
  lp.solver_message = r.solver_message;
  lp.iterations = r.iterations;
  lp.seconds = r.seconds;
  if (IsUsable(r.status)) {
    lp.max_violation = program.MaxViolation(r.y);
    if (std::optional<Eigen::VectorXd> polished = PolishLpSolution(program, r.y)) {
      r.y = *std::move(polished);
      r.objective = program.objective().dot(r.y);
      lp.polished = true;
    }
  }
  return r;
}

SolveResult SolveReplyLp(const ConvexProgram& program, ConicSolver& solver, const std::string& what,
                         FollowerReplyLp& lp) {
  SolveResult r = RecordReplyLp(program, solver, lp);
  if (!IsUsable(r.status) && r.status != SolveStatus::kInfeasible)
    throw Error(what + " ended with status " + ToString(r.status) + " (solver code " +
                std::to_string(r.solver_code) + ": " + r.solver_message + ")");
  return r;
}

StackelbergCommitment SolveCommitmentLps(const Eigen::MatrixXd& leader_payoffs,
                                         const Eigen::MatrixXd& follower_payoffs,
                                         ConicSolver& solver) {
  ValidateBimatrix(leader_payoffs, follower_payoffs, "Stackelberg commitment");
  const int n = static_cast<int>(leader_payoffs.cols());
  StackelbergCommitment best;
  for (int j = 0; j < n; ++j) {
    const ConvexProgram program = FollowerReplyProgram(leader_payoffs, follower_payoffs, j);
    FollowerReplyLp lp;
    lp.reply = j;
    const SolveResult r = RecordReplyLp(program, solver, lp);
    if (IsUsable(r.status)) {
      // An unpolished interior-point x is feasible to the solver's tolerance only.
      lp.leader_strategy = ToProbabilities(r.y.cwiseMax(0.0));
      lp.leader_value = lp.leader_strategy.dot(leader_payoffs.col(j));
      if (best.follower_reply < 0 || lp.leader_value > best.leader_value) {
        best.follower_reply = j;
        best.leader_value = lp.leader_value;
        best.leader_strategy = lp.leader_strategy;
        best.follower_value = lp.leader_strategy.dot(follower_payoffs.col(j));
      }
    }
    best.lps.push_back(std::move(lp));
  }
  return best;
}

StackelbergCommitment StrongStackelberg(const Eigen::MatrixXd& leader_payoffs,
                                        const Eigen::MatrixXd& follower_payoffs, ConicSolver& solver) {
  StackelbergCommitment best = SolveCommitmentLps(leader_payoffs, follower_payoffs, solver);
  for (const FollowerReplyLp& lp : best.lps)
    if (!IsUsable(lp.status) && lp.status != SolveStatus::kInfeasible)
      throw Error("Stackelberg commitment: the LP for follower reply " + std::to_string(lp.reply) +
                  " ended with status " + ToString(lp.status) + " (solver code " +
                  std::to_string(lp.solver_code) + ": " + lp.solver_message + ")");
  if (best.follower_reply < 0)
    throw Error("Stackelberg commitment: the solver found every follower reply's LP infeasible, "
                "but some reply is a best reply to any commitment");
  return best;
}

}  // namespace gig::finite
