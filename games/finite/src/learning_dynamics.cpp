#include "gig/finite/learning_dynamics.h"

#include <map>
#include <string>
#include <tuple>

#include "gig/error.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/normal_form.h"

namespace gig::finite {

const char* ToString(DynamicsOutcome outcome) {
  switch (outcome) {
    case DynamicsOutcome::kConverged: return "converged";
    case DynamicsOutcome::kCycled: return "cycled";
    case DynamicsOutcome::kStepLimit: return "step limit";
  }
  return "?";
}

namespace {

// The best response to `values` (one per own action): `current` when it is
// among the maxima, else the lowest maximiser.
int BestAction(const Eigen::VectorXd& values, int current) {
  const double best = values.maxCoeff();
  if (current >= 0 && values[current] == best) return current;
  for (int i = 0; i < values.size(); ++i)
    if (values[i] == best) return i;
  return 0;  // unreachable: some entry equals the maximum
}

void CheckStart(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int row, int column,
                int limit, const char* what) {
  ValidateBimatrix(a, b, what);
  if (row < 0 || row >= a.rows() || column < 0 || column >= a.cols())
    throw Error(std::string(what) + ": the start profile is out of range");
  if (limit < 1) throw Error(std::string(what) + ": the step limit must be ≥ 1");
}

}  // namespace

BestResponseTrajectory BestResponseDynamics(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            int start_row, int start_column, int max_steps) {
  CheckStart(a, b, start_row, start_column, max_steps, "best-response dynamics");
  BestResponseTrajectory result;
  int i = start_row, j = start_column, mover = 0;
  result.profiles.push_back({i, j});
  std::map<std::tuple<int, int, int>, int> seen;  // state → step first seen
  int still = 0;  // consecutive turns nobody moved
  for (int step = 0; step < max_steps; ++step) {
    const auto state = std::make_tuple(i, j, mover);
    if (auto it = seen.find(state); it != seen.end()) {
      result.outcome = DynamicsOutcome::kCycled;
      result.cycle_length = step - it->second;
      return result;
    }
    seen.emplace(state, step);
    const int before_i = i, before_j = j;
    if (mover == 0)
      i = BestAction(a.col(j), i);
    else
      j = BestAction(b.row(i).transpose(), j);
    if (i == before_i && j == before_j) {
      if (++still == 2) {  // both players at a best response
        result.outcome = DynamicsOutcome::kConverged;
        return result;
      }
    } else {
      still = 0;
      result.profiles.push_back({i, j});
    }
    mover = 1 - mover;
  }
  return result;
}

FictitiousPlayResult FictitiousPlay(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                    int start_row, int start_column, int max_rounds,
                                    double tolerance) {
  CheckStart(a, b, start_row, start_column, max_rounds, "fictitious play");
  if (!(tolerance >= 0.0)) throw Error("fictitious play: the tolerance must be ≥ 0");
  const NormalFormGame game = NormalFormGame::Bimatrix(a, b);
  Eigen::VectorXd row_counts = Eigen::VectorXd::Zero(a.rows());
  Eigen::VectorXd column_counts = Eigen::VectorXd::Zero(a.cols());
  row_counts[start_row] = 1;
  column_counts[start_column] = 1;
  FictitiousPlayResult result;
  int next_record = 1;
  for (int round = 1;; ++round) {
    const MixedProfile empirical{row_counts / round, column_counts / round};
    const double nash_conv = NashConv(game, empirical);
    const bool done = nash_conv <= tolerance || round == max_rounds;
    if (round == next_record || done) {
      result.history.push_back({round, nash_conv});
      if (round == next_record) next_record *= 2;
    }
    if (done) {
      result.row_frequencies = empirical[0];
      result.column_frequencies = empirical[1];
      result.outcome =
          nash_conv <= tolerance ? DynamicsOutcome::kConverged : DynamicsOutcome::kStepLimit;
      return result;
    }
    // Both best-respond to the other's empirical frequency, simultaneously.
    const int i = BestAction(a * empirical[1], -1);
    const int j = BestAction(b.transpose() * empirical[0], -1);
    row_counts[i] += 1;
    column_counts[j] += 1;
  }
}

}  // namespace gig::finite
