# Test suites (GoogleTest, run by ctest). One executable per area, so a
# failure points at its layer. Sources are picked up by folder.
find_package(GTest REQUIRED)
include(GoogleTest)

# gig_add_test_suite(<name> <folder> LIBS <targets...>)
function(gig_add_test_suite name folder)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE gig::framework GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    GIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GIG_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
    GIG_TEST_TRAP_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/trap-plugins"
    GIG_TEST_STALE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/stale-plugins"
    GIG_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # A unity build (make run, make test) compiles a target's sources together. Each test file
  # keeps its own names in `namespace GIG_TEST_LOCAL {`: there CMake makes that name unique per
  # file; in other builds it is empty, the anonymous namespace.
  get_target_property(unity ${name} UNITY_BUILD)
  if(unity)
    set_target_properties(${name} PROPERTIES UNITY_BUILD_UNIQUE_ID GIG_TEST_LOCAL)
  else()
    target_compile_definitions(${name} PRIVATE GIG_TEST_LOCAL=)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GIG_PLUGIN_PATH=")
endfunction()

add_subdirectory(plugins)

gig_add_test_suite(gig_framework_tests unit/framework LIBS Boost::filesystem)
# The nash dynamics test loads the concepts, the BLAS thread test the CSDP plugin.
add_dependencies(gig_framework_tests gig_concepts gig_csdp)
if(TARGET gig_csdp_impl)
  gig_add_test_suite(gig_solver_tests unit/solvers LIBS gig_csdp_impl gig_sdpa_impl gig_auto_impl gig_subspace_impl)
  # The auto solver's tests load the csdp and sdpa plugins.
  add_dependencies(gig_solver_tests gig_csdp gig_sdpa gig_auto gig_subspace)
endif()
if(TARGET gig_ipopt_impl)
  gig_add_test_suite(gig_ipopt_tests unit/ipopt LIBS gig_ipopt_impl)
endif()
if(TARGET gig_mas)
  gig_add_test_suite(gig_mas_tests unit/mas LIBS gig_mas gig_csdp_impl gig_sdpa_impl gig_subspace_impl gig_jamming_impl
    gig_events_impl gig_mas_generator_impl)
  target_include_directories(gig_mas_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/solvers)
  # The attack coalition's rules, with exact jammers as members.
  gig_add_test_suite(gig_coalition_tests unit/coalition LIBS gig_coalition_impl gig_jamming_impl)
  target_include_directories(gig_coalition_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/mas)
  # The robot and cost attackers' searches and plugins against brute force.
  gig_add_test_suite(gig_node_attack_tests unit/attackers/node LIBS gig_node_attack_impl)
  # Its examples run in the test, with the real plugins.
  add_dependencies(gig_node_attack_tests gig_node_attack gig_mas_connectivity gig_csdp gig_concepts gig_jamming)
  # Random failures (attackers/random_failures) against an own enumeration.
  gig_add_test_suite(gig_random_failures_tests unit/random_failures LIBS gig_random_failures_impl)
  # The operator anticipating random failures (the sample-average program)
  # against an own enumeration of the patterns at the returned move.
  gig_add_test_suite(gig_scenario_program_tests unit/scenario_program LIBS gig_random_failures_impl
    gig_csdp_impl)
  gig_add_test_suite(gig_integration_tests integration LIBS gig_mas)
  # The unchanged-examples test compares with a release build's results.
  set_source_files_properties(integration/examples_unchanged_test.cpp PROPERTIES
    COMPILE_DEFINITIONS "GIG_TEST_SANITIZE=\"${GIG_SANITIZE}\"")
  # The integration tests run the gig program and load the real plugins.
  add_dependencies(gig_integration_tests gig gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming
    gig_coalition)
  add_dependencies(gig_integration_tests gig_events gig_mas_generator)
  add_dependencies(gig_integration_tests gig_random_failures)
  add_dependencies(gig_integration_tests gig_node_attack)  # node-exact, anticipated by operators
  if(TARGET gig_python)  # the python: plugin provider, built with the Python module
    add_dependencies(gig_integration_tests gig_python)
    target_compile_definitions(gig_integration_tests PRIVATE GIG_TEST_HAVE_PYTHON_PROVIDER=1)
  endif()
  # The built-in plugins against the conformance kits (gig/testing), by name.
  gig_add_test_suite(gig_conformance_tests conformance LIBS gig::testing_mas gig::testing_markets
    gig::testing_finite)
  add_dependencies(gig_conformance_tests gig_csdp gig_sdpa gig_auto gig_subspace gig_mas_connectivity gig_jamming
    gig_coalition gig_node_attack)
  add_dependencies(gig_conformance_tests gig_random_failures)
  if(TARGET gig_python)  # a Python attacker against the kit (skipped without it)
    add_dependencies(gig_conformance_tests gig_python gig_python_module)
  endif()
  if(TARGET gig_markets)
    add_dependencies(gig_conformance_tests gig_markets)
  endif()
  if(TARGET gig_ipopt)  # the market firm's best responses
    add_dependencies(gig_conformance_tests gig_ipopt)
  endif()
  if(TARGET gig_finite_plugins)
    add_dependencies(gig_conformance_tests gig_finite_plugins)
  endif()
  add_dependencies(gig_conformance_tests gig_concepts)  # nash, stackelberg
  # The family-neutral kit headers compile with gig::testing alone (no
  # family's include folder): built with the conformance suite.
  add_library(gig_testing_neutral_check OBJECT kits/neutral_headers_check.cpp)
  target_link_libraries(gig_testing_neutral_check PRIVATE gig::testing GTest::gtest)
  add_dependencies(gig_conformance_tests gig_testing_neutral_check)
endif()
if(TARGET gig_mas AND TARGET gig_finite_plugins)
  # gig sweep: the library (gig_sweep) and the program; the points are case 1
  # and random finite games of the test generator plugin.
  gig_add_test_suite(gig_sweep_tests sweep LIBS gig_sweep)
  add_dependencies(gig_sweep_tests gig gig_node_attack gig_random_failures gig_jamming gig_finite_plugins gig_test_finite_generator_plugin gig_test_failing_player_plugin)
  if(GIG_MPI_FOUND)
    target_compile_definitions(gig_sweep_tests PRIVATE GIG_TEST_HAVE_MPI=1)
  endif()
endif()
if(TARGET gig_integration_tests AND TARGET gig_markets)
  # The markets integration tests load the markets and Ipopt plugins.
  add_dependencies(gig_integration_tests gig_ipopt gig_markets gig_markets_generator)
endif()
if(TARGET gig_integration_tests AND TARGET gig_finite_plugins)
  # The finite family's integration tests load its plugins and compute their
  # independent truths with gig_finite.
  add_dependencies(gig_integration_tests gig_finite_plugins)
  target_link_libraries(gig_integration_tests PRIVATE gig_finite)
  # The brute-force truth the finite unit tests use too.
  target_include_directories(gig_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/finite)
endif()
if(TARGET gig_csdp_impl AND TARGET gig_ipopt_impl)
  # CSDP, SDPA and Ipopt, linked and as plugins, from several threads (also
  # run under ThreadSanitizer: make test-tsan).
  gig_add_test_suite(gig_native_tests unit/native LIBS gig_csdp_impl gig_sdpa_impl gig_ipopt_impl)
  target_include_directories(gig_native_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/solvers)
  add_dependencies(gig_native_tests gig_csdp gig_sdpa gig_ipopt)
endif()
if(TARGET gig_mas AND TARGET gig_ipopt_impl)
  gig_add_test_suite(gig_restore_tests unit/restore LIBS gig_mas gig_ipopt_impl)
endif()
if(TARGET gig_markets_family AND TARGET gig_ipopt_impl)
  gig_add_test_suite(gig_markets_tests unit/markets LIBS gig_markets_family gig_ipopt_impl
    gig_markets_generator_impl)
endif()
if(TARGET gig_finite AND TARGET gig_csdp_impl)
  # Finite games; the commitment LPs are solved by CSDP and SDPA (linked).
  gig_add_test_suite(gig_finite_tests unit/finite LIBS gig_finite gig_csdp_impl gig_sdpa_impl)
  target_include_directories(gig_finite_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/solvers)
  # The independent truth for the equilibrium enumeration (Debian lrslib). When
  # it is missing the path is "...-NOTFOUND" and those tests fail saying so.
  find_program(GIG_LRSNASH_PROGRAM lrsnash)
  target_compile_definitions(gig_finite_tests PRIVATE GIG_LRSNASH="${GIG_LRSNASH_PROGRAM}")
endif()
add_subdirectory(install)
add_subdirectory(stress)
add_subdirectory(loading)
add_subdirectory(docs)
