// Which robots of a generated network are linked: a rule over every pair
// (of a layer and across layers alike, by 3-D distance), then the fewest and
// shortest extra links that make the network connected.
//   complete   every pair
//   disk:R     every pair at most R apart
//   knn:K      each robot and its K nearest (ties: the lower robot index);
//              a pair is linked when either is among the other's K nearest
//   degree:K   disk:R with the R at which a robot has K neighbours on
//              average (expected_degree.h); the generator sets the radius
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "point_grid.h"

namespace gig::mas::gen {

struct LinkRule {
  enum class Kind { kComplete, kDisk, kKnn, kDegree };
  Kind kind = Kind::kComplete;
  double radius = 0;  // disk; degree: the radius it chose
  int k = 0;          // knn
  double degree = 0;  // degree
};

// Parses `complete`, `disk:R` (0 < R ≤ 10⁶, finite), `knn:K` (1 ≤ K ≤ 10⁴)
// or `degree:K` (0 < K ≤ 10⁴, a number; its radius is left 0).
// nullopt when the text is none of these; `why` then says what was expected.
std::optional<LinkRule> ParseLinkRule(const std::string& text, std::string& why);

using Pair = std::pair<int, int>;  // robot indices, first < second

// The pairs the rule links, sorted; nullopt when they are more than
// `max_links` (the search stops early then).
std::optional<std::vector<Pair>> RuleLinks(const LinkRule& rule, const std::vector<Point>& points,
                                           std::size_t max_links);

// Joins the components of `links` over `points` with the fewest and
// shortest links: rounds in which every component is linked to its nearest
// robot of another component (Borůvka's rule, ties by robot indices), until
// one is left. The links added are a shortest spanning tree of the
// components (c − 1 for c components; for disk:R exactly the links longer
// than R of the robots' Euclidean minimum spanning tree). Returns them in
// the order added; `links` gets them too (kept sorted). Each round costs
// about the robots times the grid cells to the nearest other component.
std::vector<Pair> Connect(const std::vector<Point>& points, std::vector<Pair>& links);

// Adds links, shortest first (ties by robot indices), until no link is a
// bridge: each pair not yet linked, in that order, is linked when its robots
// are in different 2-edge-connected components (Tarjan's bridges) of the
// network so far, which makes every bridge between them part of a cycle.
// `links` must connect the points (Connect first) and there must be ≥ 3
// points. Returns the links added (`links` gets them too, kept sorted).
// Costs the n(n − 1)/2 pairs sorted and one bridge search per link added.
std::vector<Pair> TwoEdgeConnect(const std::vector<Point>& points, std::vector<Pair>& links);

// The links of `links` that are bridges (their removal disconnects), sorted.
std::vector<Pair> Bridges(int num_points, const std::vector<Pair>& links);

// The number of connected components (union-find).
int Components(int num_points, const std::vector<Pair>& links);

}  // namespace gig::mas::gen
