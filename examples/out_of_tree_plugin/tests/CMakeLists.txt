add_executable(conformance_test conformance_test.cpp)
target_link_libraries(conformance_test PRIVATE gig::testing GTest::gtest_main)
add_dependencies(conformance_test random-jammer huddle)
# The kits find plugins by name: these two here, gig's own beside libgig.so.
add_test(NAME conformance COMMAND conformance_test)
set_tests_properties(conformance PROPERTIES
  ENVIRONMENT "GIG_PLUGIN_PATH=${GIG_PLUGIN_OUTPUT_DIR}")
