# Plugins built only for the tests (a wrong-ABI plugin, a throwing factory, ...).
# They are written to ${CMAKE_BINARY_DIR}/tests/plugins, outside the default
# search path, so that only tests that name that folder (GIG_TEST_PLUGIN_DIR)
# see them; they are not installed.
set(GIG_TEST_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/tests/plugins)

# gig_add_test_plugin(<file-name> <source> [KIND <kinds...>] [DEFINITIONS <defs...>]
#                     [LIBS <targets...>])
# builds libgig-<file-name>.so from <source>.
set(GIG_TEST_PLUGIN_TARGETS "")
function(gig_add_test_plugin file_name source)
  cmake_parse_arguments(T "" "" "KIND;DEFINITIONS;LIBS" ${ARGN})
  string(REPLACE "-" "_" target "gig_${file_name}_plugin")
  set(kind_args "")
  if(T_KIND)
    set(kind_args KIND ${T_KIND})
  endif()
  gig_add_plugin(NAME ${target} ${kind_args} NO_INSTALL
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source} LIBS ${T_LIBS})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${file_name}
    LIBRARY_OUTPUT_DIRECTORY ${GIG_TEST_PLUGIN_OUTPUT_DIR})
  if(T_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${T_DEFINITIONS})
  endif()
  # Not a product plugin: keep it out of the list others install or depend on.
  get_property(all GLOBAL PROPERTY GIG_PLUGIN_TARGETS)
  list(REMOVE_ITEM all ${target})
  set_property(GLOBAL PROPERTY GIG_PLUGIN_TARGETS ${all})
  set(GIG_TEST_PLUGIN_TARGETS ${GIG_TEST_PLUGIN_TARGETS} ${target} PARENT_SCOPE)
endfunction()

gig_add_test_plugin(test-good good.cpp)                  # test-echo-solver, test-widget
gig_add_test_plugin(test-wrong-abi wrong_abi.cpp
  DEFINITIONS GIG_FRAMEWORK_ABI_VERSION=999)             # refused before its manifest
gig_add_test_plugin(test-throwing throwing.cpp)          # factories that fail
gig_add_test_plugin(test-wrong-kind wrong_kind.cpp)      # says solver, makes none
gig_add_test_plugin(test-not-a-plugin not_a_plugin.cpp)  # exports nothing
gig_add_test_plugin(test-failing-player failing_player.cpp)  # throws mid-run
if(TARGET gig_mas)
  gig_add_test_plugin(test-misbehaving misbehaving.cpp KIND attacker player concept
    LIBS gig_mas)                                        # break the conformance rules
endif()
gig_add_test_plugin(test-kind-mismatch kind_mismatch.cpp
  KIND attacker)                                         # built as attacker, manifest says solver

# For suites defined after this folder (tests/CMakeLists.txt adds it first).
set(GIG_TEST_PLUGIN_TARGETS ${GIG_TEST_PLUGIN_TARGETS} PARENT_SCOPE)

# The framework suite loads these at run time: build them with it. Deferred to
# the end of tests/, where the suite exists.
function(gig_test_plugins_add_dependencies)
  foreach(suite gig_framework_tests gig_integration_tests gig_conformance_tests)
    if(TARGET ${suite})
      add_dependencies(${suite} ${ARGN})
    endif()
  endforeach()
endfunction()
cmake_language(EVAL CODE "
  cmake_language(DEFER DIRECTORY [[${CMAKE_CURRENT_SOURCE_DIR}/..]]
    CALL gig_test_plugins_add_dependencies ${GIG_TEST_PLUGIN_TARGETS})")
