# gig_block_form: the reduction of a gig::ConvexProgram to the block form of
# interior-point SDP solvers and what solving it holds in memory, shared by
# solver plugins (a static library linked into each). OpenBLAS's thread
# count is libgig's (gig/single_threaded_blas.h).
add_library(gig_block_form STATIC block_form.cpp block_form_memory.cpp)
target_include_directories(gig_block_form PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_block_form PUBLIC gig::framework)
set_target_properties(gig_block_form PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
