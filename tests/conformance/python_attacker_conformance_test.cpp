// A Python attacker that removes robots (python/tests/python_plugins.py,
// WorstRobot) against the attacker kit, as a C++ robot attacker is held: its
// items and value by the rule it declares. Needs the python: provider (built
// with the Python module); skipped without it.
#include <cstdlib>

#include "gig/testing/mas_gtest.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

TEST(AttackerConformance, PythonRobotAttacker) {
  if (!DefaultRegistry().Find("python")) GTEST_SKIP() << "gig was built without the python: provider";
  // The test classes' module; gig's own package the bridge finds by itself.
  ::setenv("PYTHONPATH", GIG_SOURCE_DIR "/python/tests", 1);
  detail::Report(CheckAttacker("python:python_plugins.WorstRobot", "{budget: 1}"));
  detail::Report(CheckAttacker("python:python_plugins.WorstRobot",
                               "{budget: 1, protected_robots: [uav.1, ugv.2]}"));
}

// One that values a removal as an isolated vertex is stopped by the bridge
// itself: its declared rule contradicts the value it returns.
TEST(AttackerConformance, PythonRobotAttackerValuingAnIsolatedVertexFails) {
  if (!DefaultRegistry().Find("python")) GTEST_SKIP() << "gig was built without the python: provider";
  ::setenv("PYTHONPATH", GIG_SOURCE_DIR "/python/tests", 1);
  const Failures f = CheckAttacker("python:python_plugins.IsolatingRobot", "{budget: 1}");
  ASSERT_FALSE(f.empty());
  EXPECT_NE(f[0].find("declared rule (remaining-network) gives"), std::string::npos) << f[0];
}

}  // namespace
}  // namespace gig::testing
