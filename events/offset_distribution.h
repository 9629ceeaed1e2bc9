// The attacker's disruptive signal ε(k) of a GPS spoofing attack (paper
// §4.D: xᵢ(k+1) = xᵢ(k) + ε(k)), drawn per step from a seeded distribution:
//   offset: {distribution: uniform, lower: [0, 0, 0], upper: [0.2, 0, 0], seed: 7}
//   offset: {distribution: normal, mean: [0, 0, 0], stddev: [0.1, 0.1, 0], seed: 7}
// Each coordinate is drawn independently (two numbers: x, y; z stays). The
// generator is std::mt19937_64 and the transforms are written out (uniform:
// 53-bit fractions; normal: Box–Muller), so a seed gives the same offsets on
// every platform.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <random>

#include "gig/params.h"

namespace gig::mas {

class OffsetDistribution {
 public:
  explicit OffsetDistribution(const Params& offset);  // validates lower ≤ upper, ...
  Eigen::RowVector3d Draw();

  static std::shared_ptr<const Schema> ParamSchema();

 private:
  double Unit();  // uniform in [0, 1)
  bool normal_ = false;
  Eigen::RowVector3d a_ = Eigen::RowVector3d::Zero();  // lower or mean
  Eigen::RowVector3d b_ = Eigen::RowVector3d::Zero();  // upper or stddev
  std::mt19937_64 rng_;
};

}  // namespace gig::mas
