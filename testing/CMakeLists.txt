# The conformance kits: header-only checks that every plugin of a kind must
# pass, installed with gig (gig::testing) so that plugin authors run them too.
add_library(gig_testing INTERFACE)
add_library(gig::testing ALIAS gig_testing)
target_include_directories(gig_testing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gig_testing INTERFACE gig_mas)
set_target_properties(gig_testing PROPERTIES EXPORT_NAME testing)
