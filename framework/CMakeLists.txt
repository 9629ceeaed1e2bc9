# The framework: interfaces, registry, config, composition engine, recording.
# A shared library, so that the interfaces' type information is unique in the
# process and plugins can be cast to them.
file(GLOB GIG_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gig_framework SHARED ${GIG_FRAMEWORK_SOURCES})
add_library(gig::framework ALIAS gig_framework)
target_include_directories(gig_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gig_framework
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(gig_framework PRIVATE
  GIG_INSTALL_PLUGIN_SUBDIR="${GIG_PLUGIN_INSTALL_DIR}"
  GIG_VERSION="${PROJECT_VERSION}")
set_target_properties(gig_framework PROPERTIES OUTPUT_NAME gig)

# Writes a plugin library's index file at build time (see cmake/GigPlugin.cmake).
add_executable(gig_plugin_index tools/plugin_index_main.cpp)
target_link_libraries(gig_plugin_index PRIVATE gig_framework)
set_target_properties(gig_plugin_index PROPERTIES OUTPUT_NAME gig-plugin-index)
