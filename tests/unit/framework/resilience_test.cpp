// Resilience figures of an event, on series worked out by hand.
#include <gtest/gtest.h>

#include "gig/resilience.h"

namespace gig {
namespace GIG_TEST_LOCAL {

TEST(Resilience, WindowedEventOnAHandSeries) {
  // steps:               0    1    2    3    4    5    6    7
  const std::vector<double> v{1.0, 1.0, 0.6, 0.5, 0.9, 0.94, 0.96, 1.0};
  const Resilience r = MeasureResilience(v, EventWindow{2, 4});
  ASSERT_TRUE(r.before && r.minimum && r.steps_to_recover);
  EXPECT_EQ(*r.before, 1.0);
  EXPECT_EQ(*r.minimum, 0.5);
  // After the window (steps 5, 6, ...) the first ≥ 0.95 is step 6: 6 − 2 = 4.
  EXPECT_EQ(*r.steps_to_recover, 4);
  EXPECT_NEAR(r.deficit, 0.4 + 0.5 + 0.1, 1e-12);
}

TEST(Resilience, NeverRecoveredAndForGood) {
  const std::vector<double> v{2.0, 2.0, 1.0, 1.5, 1.8};
  const Resilience never = MeasureResilience(v, EventWindow{2, 2});
  EXPECT_FALSE(never.steps_to_recover.has_value());
  EXPECT_NEAR(never.deficit, 1.0, 1e-12);
  // For good: the window runs to the last step and recovery counts inside it.
  const std::vector<double> w{2.0, 1.0, 1.2, 1.95, 2.1};
  const Resilience good = MeasureResilience(w, EventWindow{1, -1});
  ASSERT_TRUE(good.steps_to_recover);
  EXPECT_EQ(*good.steps_to_recover, 2);  // step 3 (1.95 ≥ 1.9)
  EXPECT_NEAR(*good.minimum, 1.0, 1e-12);
  EXPECT_NEAR(good.deficit, 1.0 + 0.8 + 0.05, 1e-12);
}

TEST(Resilience, EventNotReachedHasNoFigures) {
  const Resilience r = MeasureResilience({1.0, 1.0}, EventWindow{5, 6});
  EXPECT_FALSE(r.before.has_value());
  EXPECT_FALSE(r.minimum.has_value());
  EXPECT_EQ(r.deficit, 0.0);
}

}  // namespace
}  // namespace gig
