# gig_add_plugin(NAME <name> [KIND <kinds...>] SOURCES <files...> [LIBS <targets...>]
#                [NO_INSTALL])
#
# Builds one plugin library, the same way in gig's own tree and out of tree
# (after find_package(gig)):
#  - a MODULE named libgig-<name>.so (NAME my-attacker -> libgig-my-attacker.so;
#    in gig's tree a target gig_csdp gives libgig-csdp.so), the only file
#    name the registry loads;
#  - hidden visibility, so that its only exports are the manifest symbols
#    (gig_plugin_abi, gig_plugin_manifest and, with KIND, gig_plugin_kinds);
#  - stamped with the ABI of the gig headers it is compiled against
#    (GIG_FRAMEWORK_ABI_VERSION, read back by the registry before anything else);
#  - KIND (attacker, player, solver, concept, game, or a family's own kind such
#    as weight; several allowed) is compiled in, and the registry refuses the
#    library at load if its manifest declares a plugin of another kind;
#  - written to GIG_PLUGIN_OUTPUT_DIR (default <build>/lib/gig/plugins: point
#    GIG_PLUGIN_PATH there) and installed to <libdir>/gig/plugins unless
#    NO_INSTALL.
# LIBS are linked privately: gig::mas for plugins of the MAS game, say.
include_guard(GLOBAL)
include(GNUInstallDirs)

if(NOT DEFINED GIG_PLUGIN_OUTPUT_DIR)
  set(GIG_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/gig/plugins)
endif()
if(NOT DEFINED GIG_PLUGIN_INSTALL_DIR)
  set(GIG_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/gig/plugins)
endif()

function(gig_add_plugin)
  cmake_parse_arguments(P "NO_INSTALL" "NAME" "KIND;SOURCES;LIBS" ${ARGN})
  if(NOT P_NAME)
    message(FATAL_ERROR "gig_add_plugin: NAME is required")
  endif()
  if(NOT P_SOURCES)
    message(FATAL_ERROR "gig_add_plugin(NAME ${P_NAME}): SOURCES is required")
  endif()
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gig_add_plugin(NAME ${P_NAME}): unknown arguments "
                        "${P_UNPARSED_ARGUMENTS} (expected KIND, SOURCES, LIBS, NO_INSTALL)")
  endif()
  add_library(${P_NAME} MODULE ${P_SOURCES})
  # File name: libgig-<name>.so, e.g. target gig_csdp -> libgig-csdp.so.
  string(REGEX REPLACE "^gig[_-]" "" file_name "${P_NAME}")
  string(REPLACE "_" "-" file_name "${file_name}")
  target_link_libraries(${P_NAME} PRIVATE gig::framework ${P_LIBS})
  if(P_KIND)
    list(JOIN P_KIND "," kinds)
    target_compile_definitions(${P_NAME} PRIVATE GIG_PLUGIN_KINDS="${kinds}")
  endif()
  set_target_properties(${P_NAME} PROPERTIES
    PREFIX "libgig-"
    OUTPUT_NAME "${file_name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${GIG_PLUGIN_OUTPUT_DIR}
    # Installed in <libdir>/gig/plugins: libgig.so is two folders up; gig
    # libraries of another prefix are found through the link path.
    INSTALL_RPATH "$ORIGIN/../.."
    INSTALL_RPATH_USE_LINK_PATH ON)
  if(NOT P_NO_INSTALL)
    install(TARGETS ${P_NAME} LIBRARY DESTINATION ${GIG_PLUGIN_INSTALL_DIR})
  endif()
  set_property(GLOBAL APPEND PROPERTY GIG_PLUGIN_TARGETS ${P_NAME})
endfunction()
