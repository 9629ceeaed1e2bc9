// The network an attacker of robots and links works on, as a weighted graph
// in the model's numbering: the robots still present, the links with their
// weights (0: gone), and what the attacker may take. Independent of how the
// weights came about, like attackers/jamming/cut_search.h.
//
// What remains after an attack (links cut, robots removed) is the network of
// the robots not removed, without the cut links and without every link of a
// removed robot: a removed robot is gone, not an isolated vertex (the
// "remaining-network" rule of gig/mas/attack.h).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/mas/model.h"

namespace gig::mas {

struct AttackGraph {
  int num_robots = 0;                       // robots of the model (indices < num_robots)
  const std::vector<Link>* links = nullptr;  // the model's links
  Eigen::VectorXd weights;                  // one per link; 0 when the link is gone
  std::vector<int> present;                 // robots still there, ascending
  std::vector<int> robot_candidates;        // robots the attacker may remove, ascending, present
  std::vector<int> link_candidates;         // links it may cut, ascending, weight > 0
  // Robots the exact robot search evaluates first (e.g. the previous
  // response's); ignored unless they are distinct candidates, as many as it
  // removes. It can only make the search faster, never change its result.
  std::vector<int> hint;
};

// A set of attacked items, each list ascending (model indices).
struct AttackSet {
  std::vector<int> links;
  std::vector<int> robots;
  bool operator==(const AttackSet&) const = default;
};

// The network that remains, renumbered: robots[p] is the model index of local
// robot p, and every link left (weight > 0, not cut, both ends remaining) with
// local ends, in the model's link order.
struct RemainingNetwork {
  std::vector<int> robots;      // model indices, ascending
  std::vector<int> local;       // per model robot: its local index, −1 when gone
  std::vector<Link> links;      // local ends
  std::vector<double> weights;  // one per local link
  std::vector<int> model_link;  // per local link: its model index
};
RemainingNetwork Remaining(const AttackGraph& g, const AttackSet& attack);
Eigen::MatrixXd LaplacianOf(const RemainingNetwork& net);

// λ₂ of what remains: the one evaluation every search uses, so that equal
// sets give bit-equal values. Dense below the Lanczos crossover of
// gig/mas/sparse_spectrum.h, Lanczos above it (as gig::mas::Lambda2 does).
double Lambda2Remaining(const AttackGraph& g, const AttackSet& attack);

}  // namespace gig::mas
