// gig::sdp::BasisMemory: the final subspaces of the last solves, by program
// family, so that the next solve of the same family starts from them. A
// family is the programs whose first large LMI block has the same side and the
// same coefficient pattern (one player's programs across scenario rounds and
// steps: the attack blocks and the state change the values, not which
// entries each variable touches). The subspace solver adds the lowest
// eigenvectors at y = 0 to what is remembered, so a remembered subspace can
// only make the start larger, never wrong: the stopping test is the same.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <list>
#include <mutex>
#include <utility>
#include <vector>

#include "gig/convex_program.h"

namespace gig::sdp {

// The family of a program with a large block `block` (FNV-1a over the side,
// the number of variables and every coefficient's nonzero positions).
std::uint64_t FamilyOf(const LmiBlock& block);

class BasisMemory {
 public:
  explicit BasisMemory(size_t families) : capacity_(families) {}

  // The bases remembered for `family`, one per large block of its last solve
  // (empty when none).
  std::vector<Eigen::MatrixXd> Recall(std::uint64_t family) const;
  void Remember(std::uint64_t family, std::vector<Eigen::MatrixXd> bases);

 private:
  size_t capacity_;
  mutable std::mutex mutex_;
  std::list<std::pair<std::uint64_t, std::vector<Eigen::MatrixXd>>> entries_;  // newest first
};

}  // namespace gig::sdp
