# The gig command-line program. The paper's case 1 is embedded, so that
# `gig run` with no file reproduces it.
set(GIG_EMBEDDED_CASE1 ${PROJECT_SOURCE_DIR}/examples/paper/case1.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GIG_EMBEDDED_CASE1})
file(READ ${GIG_EMBEDDED_CASE1} GIG_CASE1_TEXT)
configure_file(gig/embedded_case1.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_case1.cpp @ONLY)
# The projects of `gig new` (apps/gig/templates/<kind>/), embedded likewise.
include(${PROJECT_SOURCE_DIR}/cmake/GigEmbedTemplates.cmake)
gig_embed_templates(${CMAKE_CURRENT_SOURCE_DIR}/gig/templates ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)

# Sweeps (gig sweep): the sweep file, its points, running one, the tables and
# statistics. A library, so that tests drive it without the command line.
add_library(gig_sweep STATIC
  gig/sweep/sweep_file.cpp gig/sweep/sweep_plan.cpp gig/sweep/point_run.cpp gig/sweep/sweep_stats.cpp
  gig/sweep/sweep_table.cpp gig/sweep/sweep_session.cpp gig/sweep/launch.cpp
  gig/sweep/sweep_pairing.cpp gig/sweep/sweep_check_share.cpp gig/sweep/paired_math.cpp gig/sweep/paired_stats.cpp gig/sweep/follower_words.cpp)
target_include_directories(gig_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gig/sweep)
target_link_libraries(gig_sweep PUBLIC gig::framework nlohmann_json::nlohmann_json Boost::headers)
target_compile_definitions(gig_sweep PRIVATE GIG_APP_VERSION="${PROJECT_VERSION}")

# Figures and the report page of a run result (gig plot, gig report).
add_library(gig_plot STATIC
  gig/plot/run_data.cpp gig/plot/safe_text.cpp gig/plot/gnuplot.cpp gig/plot/figure.cpp gig/plot/style.cpp
  gig/plot/top_view.cpp gig/plot/fig_configuration.cpp gig/plot/fig_network.cpp
  gig/plot/fig_value.cpp gig/plot/fig_players.cpp gig/plot/fig_animation.cpp gig/plot/fig_resilience.cpp
  gig/plot/svg_text.cpp gig/plot/render.cpp gig/plot/report_html.cpp gig/plot/sweep_figures.cpp
  gig/plot/text_extent.cpp gig/plot/sweep_frame.cpp gig/plot/sweep_words.cpp gig/plot/sweep_paired_figures.cpp)
target_include_directories(gig_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gig)
target_link_libraries(gig_plot PUBLIC gig::framework nlohmann_json::nlohmann_json gig_sweep)

# `mpirun -np K gig sweep`: optional. Without Boost.MPI and MPI, gig sweeps
# in one process (and says so when started by mpirun).
option(GIG_WITH_MPI "build gig sweep's MPI ranks when Boost.MPI and MPI are found" ON)
set(GIG_MPI_FOUND OFF)
if(GIG_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
  if(MPI_CXX_FOUND AND TARGET Boost::mpi)
    set(GIG_MPI_FOUND ON)
  endif()
endif()
message(STATUS "gig sweep over MPI ranks: ${GIG_MPI_FOUND}")
set(GIG_MPI_FOUND ${GIG_MPI_FOUND} PARENT_SCOPE)

add_executable(gig gig/main.cpp gig/cmd_run.cpp gig/cmd_sweep.cpp gig/stop_signals.cpp gig/cmd_plugins.cpp gig/config_snippet.cpp
  gig/cmd_plot.cpp gig/cmd_report.cpp gig/cmd_designs.cpp gig/cmd_explore.cpp gig/cmd_verify.cpp gig/certificate_table.cpp gig/cmd_config.cpp gig/command_failure.cpp gig/plot_command_failure.cpp gig/config_argument.cpp gig/memory_option.cpp gig/plot_options.cpp gig/progress.cpp
  gig/cmd_generate.cpp gig/yaml_text.cpp gig/shell_word.cpp
  gig/cmd_new.cpp gig/project_template.cpp gig/project_writer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_case1.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
target_include_directories(gig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gig)
target_link_libraries(gig PRIVATE gig::framework gig_plot gig_sweep Boost::program_options)
if(GIG_MPI_FOUND)
  # The MPI ranks (sweep/sweep_mpi.cpp) are a library of their own,
  # libgig-sweep-mpi.so beside libgig.so, opened by `gig sweep` only under
  # mpirun (gig/sweep_mpi_loader.h): no other command loads OpenMPI.
  add_library(gig_sweep_mpi MODULE gig/sweep/sweep_mpi.cpp gig/sweep_mpi_entry.cpp)
  target_link_libraries(gig_sweep_mpi PRIVATE gig::framework gig_sweep Boost::mpi Boost::serialization MPI::MPI_CXX)
  target_include_directories(gig_sweep_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gig)
  target_link_options(gig_sweep_mpi PRIVATE "LINKER:-z,defs")
  set_target_properties(gig_sweep_mpi PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "gig-sweep-mpi"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    INSTALL_RPATH "$ORIGIN"
    INSTALL_RPATH_USE_LINK_PATH ON
    BUILD_WITH_INSTALL_RPATH ON)
  install(TARGETS gig_sweep_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  target_sources(gig PRIVATE gig/sweep_mpi_loader.cpp)
  target_link_libraries(gig PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(gig PRIVATE GIG_HAVE_MPI=1)
  add_dependencies(gig gig_sweep_mpi)
endif()
target_compile_definitions(gig PRIVATE GIG_APP_VERSION="${PROJECT_VERSION}")
# The plugins are loaded at run time, but `gig run` needs them built.
add_dependencies(gig gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming gig_coalition gig_events
  gig_mas_generator gig_markets_generator)
