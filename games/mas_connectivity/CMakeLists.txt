# The MAS connectivity game: a shared library with the model (so that its
# types are shared by the game, player and attacker plugins) and the plugin
# library with the game, the weight functions, the operator player and the
# network designer.
find_package(Boost 1.74 REQUIRED)  # Boost.Graph is header-only
find_package(LAPACK REQUIRED)  # dsyevd, the dense symmetric eigen-solver (symmetric_eigen.h)
add_library(gig_mas SHARED
  src/model.cpp src/network.cpp src/attack.cpp src/topology.cpp src/state.cpp
  src/mas_game.cpp src/state_record.cpp src/operator_program.cpp src/restoration.cpp
  src/symmetric_eigen.cpp src/sparse_spectrum.cpp src/team_player.cpp src/exploration.cpp src/memory_plan.cpp src/close_pairs.cpp
  src/move_rules.cpp src/attack_scenarios.cpp)
target_include_directories(gig_mas PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gig_mas PUBLIC gig::framework PRIVATE Boost::boost LAPACK::LAPACK)
# Spectra (header-only, on Eigen): Lanczos for λ₂ of large sparse Laplacians.
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h REQUIRED)
target_include_directories(gig_mas PRIVATE ${SPECTRA_INCLUDE_DIR})
set_target_properties(gig_mas PROPERTIES OUTPUT_NAME gig-mas)
add_library(gig::mas ALIAS gig_mas)  # the name plugins link, in the tree and installed

gig_add_plugin(NAME gig_mas_connectivity KIND game player weight
  SOURCES src/plugin_manifest.cpp src/exponential_decay.cpp src/operator_player.cpp
    src/designer_player.cpp
  LIBS gig_mas)

# The instance generator `mas` (kind generator): random networks written as
# complete configs (`gig generate mas`). Its own library, loaded only to generate.
add_library(gig_mas_generator_impl STATIC
  src/generator/point_grid.cpp src/generator/placement.cpp src/generator/link_rule.cpp
  src/generator/mas_generator.cpp src/generator/expected_degree.cpp src/generator/generation_warnings.cpp)
target_include_directories(gig_mas_generator_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/generator)
target_link_libraries(gig_mas_generator_impl PUBLIC gig_mas)
gig_add_plugin(NAME gig_mas_generator KIND generator SOURCES src/generator/plugin_manifest.cpp
  LIBS gig_mas_generator_impl)
