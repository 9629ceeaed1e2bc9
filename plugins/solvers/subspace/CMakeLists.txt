# The "subspace" solver plugin (libgig-subspace.so): creates its inner solver
# through the registry; its engine libgig-subspace-engine.so (opened at the
# first solve: gig/deferred_solver.h) links LAPACK for dsyevr
# (lowest_eigenpairs.h), and Spectra for the sparse checks.
find_package(LAPACK REQUIRED)
add_library(gig_subspace_impl STATIC subspace_solver.cpp restricted_program.cpp lowest_eigenpairs.cpp
            small_block_ipm.cpp low_rank_schur.cpp small_block_form.cpp small_block_rounds.cpp sparse_block_check.cpp
            feasible_value.cpp
            basis_memory.cpp subspace_memory.cpp)
target_include_directories(gig_subspace_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_subspace_impl PUBLIC gig::framework PRIVATE gig_block_form LAPACK::LAPACK)
# Spectra (header-only): Lanczos for the sparse eigenvalue checks (sparse_block_check.h).
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsSolver.h REQUIRED)
target_include_directories(gig_subspace_impl SYSTEM PRIVATE ${SPECTRA_INCLUDE_DIR})
set_target_properties(gig_subspace_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

gig_add_plugin(NAME gig_subspace KIND solver SOURCES subspace_plugin.cpp)
target_include_directories(gig_subspace PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gig_subspace SYSTEM PRIVATE ${SPECTRA_INCLUDE_DIR})
gig_add_solver_engine(PLUGIN gig_subspace SOURCES subspace_engine.cpp LIBS gig_subspace_impl)
