add_library(gig_random_failures_impl STATIC
  failure_targets.cpp risk_measure.cpp monte_carlo_interval.cpp failure_patterns.cpp
  random_failures.cpp failure_scenarios.cpp)
target_include_directories(gig_random_failures_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The jammers' target set (target_set.h) for `of: links`.
target_link_libraries(gig_random_failures_impl PUBLIC gig_mas gig_jamming_impl)
gig_add_plugin(NAME gig_random_failures KIND follower SOURCES plugin_manifest.cpp
  LIBS gig_random_failures_impl)
