// The network's topology as a Boost.Graph graph: connectivity, components and
// bridges come from the graph, never from a floating-point test on λ₂.
#pragma once

#include <vector>

#include "gig/mas/model.h"

namespace gig::mas {

struct Topology {
  int num_components = 0;
  std::vector<int> component;  // component index of each robot
  std::vector<int> bridges;    // indices (into the links) of cut links
  bool connected() const { return num_components == 1; }
};

// The graph of the links with weight > 0 that are not in `removed`.
Topology AnalyseTopology(int n, const std::vector<Link>& links, const Eigen::VectorXd& weights,
                         const std::vector<bool>& removed = {});

}  // namespace gig::mas
