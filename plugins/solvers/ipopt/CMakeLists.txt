# Ipopt solver plugin: gig_ipopt_impl (the solver class, a static library that
# the tests link directly) and the plugin module libgig-ipopt.so (the manifest).
# Ipopt 3.11 (Debian: coinor-libipopt-dev) ships a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(gig_ipopt_impl STATIC ipopt_solver.cpp ipopt_options.cpp)
target_include_directories(gig_ipopt_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_ipopt_impl
  PUBLIC gig::framework
  PRIVATE PkgConfig::IPOPT Threads::Threads)
set_target_properties(gig_ipopt_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

gig_add_plugin(NAME gig_ipopt KIND solver SOURCES ipopt_plugin.cpp LIBS gig_ipopt_impl)
