# The "auto" solver plugin (libgig-auto.so): creates its two solvers through
# the registry, so it links no solver library itself.
add_library(gig_auto_impl STATIC size_switch_solver.cpp)
target_include_directories(gig_auto_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_auto_impl PUBLIC gig::framework)
set_target_properties(gig_auto_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

gig_add_plugin(NAME gig_auto KIND solver SOURCES auto_plugin.cpp LIBS gig_auto_impl)
