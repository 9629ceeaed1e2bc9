// Two learning dynamics on a bimatrix game (A, B), deterministic: ties
// between best responses go to the lowest action index, and a player whose
// current action is already a best response keeps it.
//
// Best-response dynamics: from a pure profile the players move in turn (row,
// column, row, ...), each switching to a best response to the other's
// current action. A profile where neither moves is a pure Nash equilibrium
// (converged); since the process is deterministic, a repeated (profile,
// mover) state means it cycles for ever (e.g. matching pennies).
//
// Fictitious play (Brown 1951; Robinson 1951 proved convergence of the
// empirical frequencies in zero-sum games): each round both players best-
// respond to the other's empirical frequency of past play; the result is the
// empirical profile and its NashConv over time (gig/finite/mixed_profile.h),
// which shows how slowly it approaches equilibrium.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

namespace gig::finite {

enum class DynamicsOutcome {
  kConverged,   // reached a (pure, for BR dynamics) equilibrium, to tolerance for FP
  kCycled,      // BR dynamics only: a state repeated
  kStepLimit,   // neither within the step limit
};
const char* ToString(DynamicsOutcome outcome);

struct BestResponseTrajectory {
  std::vector<std::pair<int, int>> profiles;  // the start, then after each move
  DynamicsOutcome outcome = DynamicsOutcome::kStepLimit;
  int cycle_length = 0;  // turns in the cycle, idle turns included (kCycled only)
};

BestResponseTrajectory BestResponseDynamics(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            int start_row, int start_column, int max_steps);

struct FictitiousPlayPoint {
  int round = 0;      // plays so far (the initial play is round 1)
  double nash_conv = 0;  // NashConv of the empirical profile after that round
};

struct FictitiousPlayResult {
  Eigen::VectorXd row_frequencies, column_frequencies;  // at the end
  std::vector<FictitiousPlayPoint> history;  // rounds 1, 2, 4, 8, ... and the last
  DynamicsOutcome outcome = DynamicsOutcome::kStepLimit;
};

// Starts from the pure profile (start_row, start_column) as the first play
// and stops when the empirical profile's NashConv ≤ tolerance or after
// max_rounds plays.
FictitiousPlayResult FictitiousPlay(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                    int start_row, int start_column, int max_rounds,
                                    double tolerance);

}  // namespace gig::finite
