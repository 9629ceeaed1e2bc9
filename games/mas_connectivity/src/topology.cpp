#include "gig/mas/topology.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/biconnected_components.hpp>
#include <boost/graph/connected_components.hpp>
#include <map>

namespace gig::mas {

namespace {
struct EdgeData {
  int link = -1;
};
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                    boost::no_property, EdgeData>;
}  // namespace

Topology AnalyseTopology(int n, const std::vector<Link>& links, const Eigen::VectorXd& weights,
                         const std::vector<bool>& removed) {
  Graph g(n);
  for (size_t k = 0; k < links.size(); ++k) {
    if (!removed.empty() && removed[k]) continue;
    if (!(weights(k) > 0.0)) continue;
    boost::add_edge(links[k].i, links[k].j, EdgeData{static_cast<int>(k)}, g);
  }
  Topology t;
  t.component.assign(n, 0);
  t.num_components = n == 0 ? 0 : static_cast<int>(boost::connected_components(g, t.component.data()));

  // Bridges: edges that are their own biconnected component and whose removal
  // splits a component; equivalently articulation edges. A biconnected
  // component with a single edge is a bridge.
  std::map<Graph::edge_descriptor, std::size_t> comp_of;
  auto comp_map = boost::make_assoc_property_map(comp_of);
  const std::size_t num_bicomp = boost::biconnected_components(g, comp_map);
  std::vector<int> edges_in(num_bicomp, 0);
  for (const auto& [edge, c] : comp_of) ++edges_in[c];
  for (const auto& [edge, c] : comp_of)
    if (edges_in[c] == 1) t.bridges.push_back(g[edge].link);
  std::sort(t.bridges.begin(), t.bridges.end());
  return t;
}

}  // namespace gig::mas
