# The gig command-line program. The paper's case 1 is embedded, so that
# `gig run` with no file reproduces it.
set(GIG_EMBEDDED_CASE1 ${PROJECT_SOURCE_DIR}/examples/paper/case1.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GIG_EMBEDDED_CASE1})
file(READ ${GIG_EMBEDDED_CASE1} GIG_CASE1_TEXT)
configure_file(gig/embedded_case1.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_case1.cpp @ONLY)

add_executable(gig gig/main.cpp gig/cmd_run.cpp gig/cmd_plugins.cpp gig/config_snippet.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_case1.cpp)
target_include_directories(gig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gig)
target_link_libraries(gig PRIVATE gig::framework Boost::program_options)
target_compile_definitions(gig PRIVATE GIG_APP_VERSION="${PROJECT_VERSION}")
# The plugins are loaded at run time, but `gig run` needs them built.
add_dependencies(gig gig_csdp gig_sdpa gig_auto gig_concepts gig_mas_connectivity gig_jamming)
