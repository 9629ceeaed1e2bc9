// The cut search on its own, fed link weights that are not numbers: every λ₂
// is NaN, so no subset ties with the least value. The search must say so
// (an Error), not read an empty list of candidates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cut_search.h"
#include "gig/error.h"

namespace gig::mas {
namespace GIG_TEST_LOCAL {

// A 4-cycle with a chord; every link a candidate.
struct Graph {
  std::vector<Link> links{{0, 1}, {1, 2}, {2, 3}, {0, 3}, {0, 2}};
  CutGraph g;
  explicit Graph(double weight) {
    g.num_robots = 4;
    g.links = &links;
    g.weights = Eigen::VectorXd::Constant(static_cast<int>(links.size()), weight);
    for (int k = 0; k < static_cast<int>(links.size()); ++k) g.candidates.push_back(k);
  }
};

TEST(CutSearchNonFinite, NanWeightsAreAnErrorForBothExactSearches) {
  const Graph nan(std::numeric_limits<double>::quiet_NaN());
  for (int budget : {1, 2, 3}) {
    EXPECT_THROW(ExactCut(nan.g, budget, CutSearch::kBranchAndBound), Error) << budget;
    EXPECT_THROW(ExactCut(nan.g, budget, CutSearch::kEnumerate), Error) << budget;
  }
}

TEST(CutSearchNonFinite, OneNanWeightIsAnErrorToo) {
  // The cut Laplacians are the full one minus the cut links, so one NaN
  // weight makes every λ₂ NaN, also after cutting that link.
  Graph graph(1.0);
  graph.g.weights(4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ExactCut(graph.g, 2, CutSearch::kBranchAndBound), Error);
  EXPECT_THROW(ExactCut(graph.g, 2, CutSearch::kEnumerate), Error);
}

TEST(CutSearchNonFinite, FiniteWeightsStillWork) {
  const Graph graph(1.0);
  const CutResult r = ExactCut(graph.g, 1, CutSearch::kEnumerate);
  EXPECT_TRUE(std::isfinite(r.value));
  EXPECT_EQ(r.links.size(), 1u);
}

}  // namespace
}  // namespace gig::mas
