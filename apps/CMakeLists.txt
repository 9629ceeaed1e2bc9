# The gig command-line program. The paper's case 1 is embedded, so that
# `gig run` with no file reproduces it.
set(GIG_EMBEDDED_CASE1 ${PROJECT_SOURCE_DIR}/examples/paper/case1.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GIG_EMBEDDED_CASE1})
file(READ ${GIG_EMBEDDED_CASE1} GIG_CASE1_TEXT)
configure_file(gig/embedded_case1.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_case1.cpp @ONLY)

# Figures and the report page of a run result (gig plot, gig report).
add_library(gig_plot STATIC
  gig/plot/run_data.cpp gig/plot/safe_text.cpp gig/plot/gnuplot.cpp gig/plot/figure.cpp gig/plot/style.cpp
  gig/plot/top_view.cpp gig/plot/fig_configuration.cpp gig/plot/fig_network.cpp
  gig/plot/fig_value.cpp gig/plot/fig_players.cpp gig/plot/fig_animation.cpp gig/plot/fig_resilience.cpp
  gig/plot/svg_text.cpp gig/plot/render.cpp gig/plot/report_html.cpp)
target_include_directories(gig_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gig)
target_link_libraries(gig_plot PUBLIC gig::framework nlohmann_json::nlohmann_json)

add_executable(gig gig/main.cpp gig/cmd_run.cpp gig/cmd_plugins.cpp gig/config_snippet.cpp
  gig/cmd_plot.cpp gig/cmd_report.cpp gig/plot_options.cpp gig/progress.cpp
  gig/cmd_generate.cpp gig/yaml_text.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_case1.cpp)
target_include_directories(gig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gig)
target_link_libraries(gig PRIVATE gig::framework gig_plot Boost::program_options)
target_compile_definitions(gig PRIVATE GIG_APP_VERSION="${PROJECT_VERSION}")
# The plugins are loaded at run time, but `gig run` needs them built.
add_dependencies(gig gig_csdp gig_sdpa gig_auto gig_concepts gig_mas_connectivity gig_jamming gig_events
  gig_mas_generator gig_markets_generator)
