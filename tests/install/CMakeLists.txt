# gig installed and built against out of tree, as a user does: one fixture
# (projects_setup.sh: gig installed once, every `gig new` kind and
# examples/out_of_tree_plugin configured and built against the install in one
# CMake project), then the tests that read it. Slow (the projects compiled):
# label `slow`; a high COST starts them first in a parallel ctest, beside the
# other tests, so that they do not end the run alone.
add_test(NAME InstalledGig.SetUpProjects
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/projects_setup.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}" "${GIG_SANITIZE_FLAGS}")
set_tests_properties(InstalledGig.SetUpProjects PROPERTIES
  TIMEOUT 900
  COST 20000
  FIXTURES_SETUP installed_gig
  LABELS "slow;install"
  ENVIRONMENT "GIG_PLUGIN_PATH=")

# `gig new`: each kind's project built against the install, its tests and
# config run; and a plugin missing its LIBS fails to link.
add_test(NAME GigNew.TemplatesBuildTestAndRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/templates_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(GigNew.TemplatesBuildTestAndRun PROPERTIES
  TIMEOUT 300
  COST 20000
  FIXTURES_REQUIRED installed_gig
  LABELS "slow;install"
  ENVIRONMENT "GIG_PLUGIN_PATH=")

# The example built against the install, its plugins and tests, the prefix
# moved and the example run by the installed gig. After the templates test,
# whose projects use the prefix where it was installed.
add_executable(gig_out_of_tree_run_check out_of_tree_run_check.cpp)
target_link_libraries(gig_out_of_tree_run_check PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME OutOfTreePlugin.InstallBuildAndRun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.sh
    ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gig_out_of_tree_run_check>)
set_tests_properties(OutOfTreePlugin.InstallBuildAndRun PROPERTIES
  TIMEOUT 300
  COST 20000
  FIXTURES_REQUIRED installed_gig
  DEPENDS GigNew.TemplatesBuildTestAndRun
  LABELS "slow;install"
  ENVIRONMENT "GIG_PLUGIN_PATH=")
