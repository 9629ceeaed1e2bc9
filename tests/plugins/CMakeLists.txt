# Plugins built only for the tests (a wrong-ABI plugin, a throwing factory, ...).
# They are written to ${CMAKE_BINARY_DIR}/tests/plugins, outside the default
# search path, so that only tests that name that folder (GIG_TEST_PLUGIN_DIR)
# see them; they are not installed.
set(GIG_TEST_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/tests/plugins)

# gig_add_test_plugin(<file-name> <source> [KIND <kinds...>] [DEFINITIONS <defs...>]
#                     [LIBS <targets...>] [NO_INDEX])
# builds libgig-<file-name>.so from <source>, with its index unless NO_INDEX
# (libraries gig-plugin-index refuses: the tests load them by path).
set(GIG_TEST_PLUGIN_TARGETS "")
function(gig_add_test_plugin file_name source)
  cmake_parse_arguments(T "NO_INDEX" "" "KIND;DEFINITIONS;LIBS" ${ARGN})
  string(REPLACE "-" "_" target "gig_${file_name}_plugin")
  set(kind_args "")
  if(T_KIND)
    set(kind_args KIND ${T_KIND})
  endif()
  set(index_arg "")
  if(T_NO_INDEX)
    set(index_arg NO_INDEX)
  endif()
  gig_add_plugin(NAME ${target} ${kind_args} NO_INSTALL ${index_arg}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source} LIBS ${T_LIBS})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${file_name}
    LIBRARY_OUTPUT_DIRECTORY ${GIG_TEST_PLUGIN_OUTPUT_DIR}
    INSTALL_RPATH "$ORIGIN/../../lib")  # <build>/tests/plugins -> <build>/lib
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
gig_add_test_plugin(test-wrong-abi wrong_abi.cpp NO_INDEX
  DEFINITIONS GIG_FRAMEWORK_ABI_VERSION=999)             # refused before its manifest
# Its index says ABI 999 too (as gig-plugin-index of that gig would write it):
# discovery refuses it from the index alone.
configure_file(wrong_abi.index.json
  ${GIG_TEST_PLUGIN_OUTPUT_DIR}/libgig-test-wrong-abi.index.json COPYONLY)
gig_add_test_plugin(test-throwing throwing.cpp)          # factories that fail
# One plugin built against an older follower interface, one current: in a
# folder of its own, so that its refusal is seen only by the test that asks.
# Its index is the one the older gig's gig-plugin-index wrote (this one refuses
# to index a stale plugin).
gig_add_test_plugin(test-stale-interface stale_interface.cpp NO_INDEX)
set_target_properties(gig_test_stale_interface_plugin PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/stale-plugins)
configure_file(stale_interface.index.json
  ${CMAKE_BINARY_DIR}/tests/stale-plugins/libgig-test-stale-interface.index.json COPYONLY)
gig_add_test_plugin(test-wrong-kind wrong_kind.cpp)      # says solver, makes none
gig_add_test_plugin(test-not-a-plugin not_a_plugin.cpp NO_INDEX)  # exports nothing
gig_add_test_plugin(test-failing-player failing_player.cpp)  # throws mid-run
gig_add_test_plugin(test-finite-generator finite_generator.cpp KIND generator)  # sweeps of seeds
if(TARGET gig_mas)
  gig_add_test_plugin(test-misbehaving misbehaving.cpp KIND follower player concept
    LIBS gig_mas)                                        # break the conformance rules
  gig_add_test_plugin(test-robot-attackers robot_attackers.cpp KIND follower player
    LIBS gig_mas)                                        # remove robots, rightly and wrongly
endif()
if(TARGET gig_finite)
  gig_add_test_plugin(test-misbehaving-finite misbehaving_finite.cpp KIND player concept
    LIBS gig_finite)                                     # break the family-neutral rules
endif()
gig_add_test_plugin(test-kind-mismatch kind_mismatch.cpp NO_INDEX
  KIND follower)                                         # built as attacker, manifest says solver
# Its index agrees with its manifest (a solver): the KIND check at load refuses it.
configure_file(kind_mismatch.index.json
  ${GIG_TEST_PLUGIN_OUTPUT_DIR}/libgig-test-kind-mismatch.index.json COPYONLY)
# Says when it is loaded; in a folder of its own so that only the tests of
# what gets loaded put it on the search path.
gig_add_test_plugin(test-trap trap.cpp)
set_target_properties(gig_test_trap_plugin PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/trap-plugins)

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
