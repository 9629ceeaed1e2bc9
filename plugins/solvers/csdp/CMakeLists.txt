# CSDP solver plugin: gig_csdp_impl (the solver class, a static library that the
# tests link directly), the plugin module libgig-csdp.so (the manifest and the
# option checks, no CSDP) and its engine libgig-csdp-engine.so (the solver with
# CSDP, BLAS and LAPACK, opened at the first solve: gig/deferred_solver.h).
# CSDP (Debian: libsdp-dev) ships no CMake or pkg-config file.
find_path(CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(CSDP_LIBRARY NAMES sdp)
if(NOT CSDP_INCLUDE_DIR OR NOT CSDP_LIBRARY)
  message(FATAL_ERROR
    "CSDP, the default SDP solver, was not found (header csdp/declarations.h, "
    "library libsdp). On Debian: apt-get install libsdp-dev")
endif()

# libsdp.so records its own BLAS/LAPACK dependencies; a static libsdp.a would
# not, so link them too when CMake can find them.
find_package(BLAS QUIET)
find_package(LAPACK QUIET)

add_library(gig_csdp_impl STATIC csdp_solver.cpp csdp_options.cpp csdp_memory.cpp)
target_include_directories(gig_csdp_impl
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CSDP_INCLUDE_DIR})
target_link_libraries(gig_csdp_impl
  PUBLIC gig::framework
  PRIVATE gig_block_form ${CSDP_LIBRARY} ${CMAKE_DL_LIBS} Threads::Threads)
if(LAPACK_FOUND)
  target_link_libraries(gig_csdp_impl PRIVATE LAPACK::LAPACK)
endif()
if(BLAS_FOUND)
  target_link_libraries(gig_csdp_impl PRIVATE BLAS::BLAS)
endif()
set_target_properties(gig_csdp_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

gig_add_plugin(NAME gig_csdp KIND solver SOURCES csdp_plugin.cpp csdp_options.cpp)
target_include_directories(gig_csdp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gig_add_solver_engine(PLUGIN gig_csdp SOURCES csdp_engine.cpp LIBS gig_csdp_impl)
