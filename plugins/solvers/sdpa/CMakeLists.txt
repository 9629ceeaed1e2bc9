# SDPA solver plugin: gig_sdpa_impl (the solver class, a static library that
# the tests link directly), the plugin module libgig-sdpa.so (the manifest and
# the option checks, no SDPA) and its engine libgig-sdpa-engine.so (the solver
# with SDPA, MUMPS, BLAS and LAPACK, opened at the first solve:
# gig/deferred_solver.h).
# SDPA 7.3 (Debian: libsdpa-dev) is a static library, libsdpa.a, with no CMake
# or pkg-config file; it needs sequential MUMPS, LAPACK, BLAS and pthreads.
find_path(SDPA_INCLUDE_DIR sdpa_call.h)
find_library(SDPA_LIBRARY NAMES libsdpa.a sdpa)
find_library(SDPA_DMUMPS_LIBRARY NAMES dmumps_seq)
find_library(SDPA_MUMPS_COMMON_LIBRARY NAMES mumps_common_seq)
find_library(SDPA_MPISEQ_LIBRARY NAMES mpiseq_seq)
find_library(SDPA_PORD_LIBRARY NAMES pord_seq)
if(NOT SDPA_INCLUDE_DIR OR NOT SDPA_LIBRARY OR NOT SDPA_DMUMPS_LIBRARY
   OR NOT SDPA_MUMPS_COMMON_LIBRARY OR NOT SDPA_MPISEQ_LIBRARY OR NOT SDPA_PORD_LIBRARY)
  message(FATAL_ERROR
    "SDPA was not found (header sdpa_call.h, libsdpa.a, sequential MUMPS "
    "libdmumps_seq, libmumps_common_seq, libmpiseq_seq, libpord_seq). "
    "On Debian: apt-get install libsdpa-dev")
endif()
find_package(LAPACK REQUIRED)
find_package(BLAS REQUIRED)

add_library(gig_sdpa_impl STATIC sdpa_solver.cpp sdpa_options.cpp sdpa_memory.cpp)
target_include_directories(gig_sdpa_impl
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${SDPA_INCLUDE_DIR})
target_link_libraries(gig_sdpa_impl
  PUBLIC gig::framework
  PRIVATE gig_block_form ${SDPA_LIBRARY} ${SDPA_DMUMPS_LIBRARY} ${SDPA_MUMPS_COMMON_LIBRARY}
          ${SDPA_MPISEQ_LIBRARY} ${SDPA_PORD_LIBRARY} LAPACK::LAPACK BLAS::BLAS
          Threads::Threads)
set_target_properties(gig_sdpa_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

gig_add_plugin(NAME gig_sdpa KIND solver SOURCES sdpa_plugin.cpp sdpa_options.cpp)
target_include_directories(gig_sdpa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gig_add_solver_engine(PLUGIN gig_sdpa SOURCES sdpa_engine.cpp LIBS gig_sdpa_impl)
