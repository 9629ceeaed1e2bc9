// The check of every point, shared by an MPI sweep's ranks: rank r of K
// checks the points i with i % K == r and sends rank 0 its verdicts as one
// message; rank 0 merges them. The points, hashes, warnings and the error
// reported are those of CheckPoints in one process: a share stops at its
// first bad point, and the merge reports the bad point of lowest index.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep_plan.h"

namespace gig::sweep {

struct CheckShare {
  std::vector<std::size_t> indices;  // the points checked, in point order
  std::vector<CheckedPoint> points;  // their verdicts, in the same order
  // The first of the share's points that failed its check (the error as its
  // kind and fields, so that rank 0 throws the same error), or none.
  struct Failure {
    std::size_t index = 0;
    std::string kind;  // "config", "plugin" or "error"
    std::string path, message, file;
    int line = -1;
  };
  std::optional<Failure> failure;
};

// Rank `rank` of `ranks`'s share. Never throws for a bad point: its error is
// the share's failure.
CheckShare CheckShareOf(const SweepPlan& plan, const PointMaker& maker, const Registry& registry, int rank, int ranks);

// A share that could not be checked at all (the rank could not read the
// sweep): the failure `message` at the share's first point.
CheckShare FailedShare(int rank, std::string message);

// The share as one message and back. FromText throws gig::Error on a
// message that is not a share.
std::string ShareText(const CheckShare& share);
CheckShare ShareFromText(const std::string& text);

// Every point's verdict in point order, from shares that together cover the
// points; throws the error of the failed point of lowest index (ConfigError,
// PluginError or Error, as CheckPoints would have thrown it).
std::vector<CheckedPoint> MergeShares(std::vector<CheckShare> shares, std::size_t points);

}  // namespace gig::sweep
