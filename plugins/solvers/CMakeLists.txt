# gig_add_solver_engine(PLUGIN <plugin target> SOURCES <files...> LIBS <targets...>)
# The engine of a solver plugin (gig/deferred_solver.h): the solver with its
# numeric libraries, a MODULE libgig-<name>-engine.so (PLUGIN gig_csdp ->
# libgig-csdp-engine.so) in lib/gig/engines, beside the plugin folder and
# never searched by the registry; built with its plugin, opened by it at the
# first solve. Like a plugin: hidden visibility (its one entry is exported
# explicitly), -z defs, RUNPATH $ORIGIN/../.. (libgig.so) and the folders of
# what it links, the same in the build and the install tree.
get_filename_component(GIG_ENGINE_OUTPUT_DIR ${GIG_PLUGIN_OUTPUT_DIR} DIRECTORY)
set(GIG_ENGINE_OUTPUT_DIR ${GIG_ENGINE_OUTPUT_DIR}/engines)
function(gig_add_solver_engine)
  cmake_parse_arguments(E "" "PLUGIN" "SOURCES;LIBS" ${ARGN})
  string(REGEX REPLACE "^gig[_-]" "" file_name "${E_PLUGIN}")
  string(REPLACE "_" "-" file_name "${file_name}")
  set(target ${E_PLUGIN}_engine)
  add_library(${target} MODULE ${E_SOURCES})
  target_link_libraries(${target} PRIVATE gig::framework ${E_LIBS})
  if(NOT (CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND
          "${CMAKE_CXX_FLAGS} ${CMAKE_MODULE_LINKER_FLAGS} ${GIG_SANITIZE_FLAGS}" MATCHES "-fsanitize"))
    target_link_options(${target} PRIVATE "LINKER:-z,defs")
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "libgig-"
    OUTPUT_NAME "${file_name}-engine"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${GIG_ENGINE_OUTPUT_DIR}
    INSTALL_RPATH "$ORIGIN/../.."
    INSTALL_RPATH_USE_LINK_PATH ON
    BUILD_WITH_INSTALL_RPATH ON)
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gig/engines)
  add_dependencies(${E_PLUGIN} ${target})
endfunction()

add_subdirectory(block_form)
add_subdirectory(csdp)
add_subdirectory(ipopt)
add_subdirectory(sdpa)
add_subdirectory(subspace)
add_subdirectory(auto)
