# gig_add_plugin(NAME <target> SOURCES <files...> [LIBS <targets...>])
# Builds one plugin library: a MODULE with hidden visibility whose only
# exports are the manifest symbols, stamped with the framework ABI version
# and placed where the registry looks in the build tree.
function(gig_add_plugin)
  cmake_parse_arguments(P "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_library(${P_NAME} MODULE ${P_SOURCES})
  # File name: libgig-<name>.so, e.g. target gig_csdp -> libgig-csdp.so.
  string(REGEX REPLACE "^gig_" "" file_name "${P_NAME}")
  string(REPLACE "_" "-" file_name "${file_name}")
  target_link_libraries(${P_NAME} PRIVATE gig::framework ${P_LIBS})
  set_target_properties(${P_NAME} PROPERTIES
    PREFIX "libgig-"
    OUTPUT_NAME "${file_name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${GIG_PLUGIN_OUTPUT_DIR})
  set_property(GLOBAL APPEND PROPERTY GIG_PLUGIN_TARGETS ${P_NAME})
endfunction()
