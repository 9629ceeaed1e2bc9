// Which robots of a generated network are linked: a rule over every pair
// (of a layer and across layers alike, by 3-D distance), then the fewest and
// shortest extra links that make the network connected.
//   complete   every pair
//   disk:R     every pair at most R apart
//   knn:K      each robot and its K nearest (ties: the lower robot index);
//              a pair is linked when either is among the other's K nearest
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "point_grid.h"

namespace gig::mas::gen {

struct LinkRule {
  enum class Kind { kComplete, kDisk, kKnn };
  Kind kind = Kind::kComplete;
  double radius = 0;  // disk
  int k = 0;          // knn
};

// Parses `complete`, `disk:R` (0 < R ≤ 10⁶, finite) or `knn:K` (1 ≤ K ≤ 10⁴).
// nullopt when the text is none of these; `why` then says what was expected.
std::optional<LinkRule> ParseLinkRule(const std::string& text, std::string& why);

using Pair = std::pair<int, int>;  // robot indices, first < second

// The pairs the rule links, sorted; nullopt when they are more than
// `max_links` (the search stops early then).
std::optional<std::vector<Pair>> RuleLinks(const LinkRule& rule, const std::vector<Point>& points,
                                           std::size_t max_links);

// Joins the components of `links` over `points`: while the network is not
// connected, the shortest pair between the part that holds the largest
// component and any other robot is linked (Prim's rule on the components,
// so the links added are a shortest spanning tree of them). Returns the
// links added, in the order added; `links` gets them too (kept sorted).
// Costs O(m · n) for m robots outside the largest component.
std::vector<Pair> Connect(const std::vector<Point>& points, std::vector<Pair>& links);

// The number of connected components (union-find).
int Components(int num_points, const std::vector<Pair>& links);

}  // namespace gig::mas::gen
