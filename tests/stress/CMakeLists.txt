# The results stress test (not a unit test): runs killed at random times and
# concurrent runs into one folder. A short version runs with ctest; the full
# one is `bash tests/stress/results_stress.sh build/bin/gig
# build/bin/gig_check_results examples/paper/case1.yaml 100 50`.
add_executable(gig_check_results check_results.cpp)
target_link_libraries(gig_check_results PRIVATE gig::framework)
if(TARGET gig)
  add_test(NAME ResultsStress.TenKillsFiveConcurrentPairs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results_stress.sh $<TARGET_FILE:gig>
      $<TARGET_FILE:gig_check_results> ${PROJECT_SOURCE_DIR}/examples/paper/case1.yaml 10 5)
  set_tests_properties(ResultsStress.TenKillsFiveConcurrentPairs PROPERTIES TIMEOUT 60)
endif()
