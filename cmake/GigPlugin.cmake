# gig_add_plugin(NAME <name> [KIND <kinds...>] SOURCES <files...> [LIBS <targets...>]
#                [NO_INSTALL] [NO_INDEX])
#
# Builds one plugin library, the same way in gig's own tree and out of tree
# (after find_package(gig)):
#  - a MODULE named libgig-<name>.so (NAME my-attacker -> libgig-my-attacker.so;
#    in gig's tree a target gig_csdp gives libgig-csdp.so), the only file
#    name the registry considers;
#  - its index file beside it, libgig-<name>.index.json: after linking,
#    gig-plugin-index (gig::plugin_index) loads the new library and writes
#    the plugins its manifest declares (name, kind, version, ABI). The
#    registry reads indexes to find plugins and loads only the libraries whose
#    plugins a config uses; a library without an index is never loaded
#    (NO_INDEX: for a library that is only ever loaded by its path);
#  - hidden visibility, so that its only exports are the manifest symbols
#    (gig_plugin_abi, gig_plugin_manifest and, with KIND, gig_plugin_kinds);
#  - stamped with the ABI of the gig headers it is compiled against
#    (GIG_FRAMEWORK_ABI_VERSION, read back by the registry before anything else);
#  - KIND (follower, player, solver, concept, game, event, generator, or a
#    family's own kind such as weight; several allowed) is compiled in, and the registry refuses the
#    library at load if its manifest declares a plugin of another kind;
#  - its RUNPATH is the same in the build and the install tree: $ORIGIN/../..
#    (libgig.so beside gig's plugin folder) and the absolute folders of the
#    libraries it links; never an empty or relative entry, which the dynamic
#    loader would read relative to the working directory;
#  - written to GIG_PLUGIN_OUTPUT_DIR (default <build>/lib/gig/plugins: point
#    GIG_PLUGIN_PATH there) and installed, with its index, to
#    <libdir>/gig/plugins unless NO_INSTALL;
#  - linked with -z defs: every symbol it uses must come from the libraries
#    it links, so a missing LIBS entry (a MAS plugin without gig::mas) is a
#    link error naming the symbol, not "undefined symbol" when gig loads it.
#    Off in a Clang sanitizer build, whose runtimes are linked into
#    executables only (a plugin's references to them are resolved at load).
# LIBS are linked privately: gig::mas for plugins of the MAS game, say
# (docs/plugin_guide.md lists which each kind needs).
# Once per directory, not per CMake run: plugin projects added side by side
# to one build (add_subdirectory), each with its find_package(gig), each get
# the defaults below in their own directory scope.
include_guard(DIRECTORY)
include(GNUInstallDirs)

if(NOT DEFINED GIG_PLUGIN_OUTPUT_DIR)
  set(GIG_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/gig/plugins)
endif()
if(NOT DEFINED GIG_PLUGIN_INSTALL_DIR)
  set(GIG_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/gig/plugins)
endif()

function(gig_add_plugin)
  cmake_parse_arguments(P "NO_INSTALL;NO_INDEX" "NAME" "KIND;SOURCES;LIBS" ${ARGN})
  if(NOT P_NAME)
    message(FATAL_ERROR "gig_add_plugin: NAME is required")
  endif()
  if(NOT P_SOURCES)
    message(FATAL_ERROR "gig_add_plugin(NAME ${P_NAME}): SOURCES is required")
  endif()
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gig_add_plugin(NAME ${P_NAME}): unknown arguments "
                        "${P_UNPARSED_ARGUMENTS} (expected KIND, SOURCES, LIBS, NO_INSTALL, NO_INDEX)")
  endif()
  add_library(${P_NAME} MODULE ${P_SOURCES})
  # File name: libgig-<name>.so, e.g. target gig_csdp -> libgig-csdp.so.
  string(REGEX REPLACE "^gig[_-]" "" file_name "${P_NAME}")
  string(REPLACE "_" "-" file_name "${file_name}")
  target_link_libraries(${P_NAME} PRIVATE gig::framework ${P_LIBS})
  if(NOT (CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND
          "${CMAKE_CXX_FLAGS} ${CMAKE_MODULE_LINKER_FLAGS} ${GIG_SANITIZE_FLAGS}" MATCHES "-fsanitize"))
    target_link_options(${P_NAME} PRIVATE "LINKER:-z,defs")
  endif()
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
    INSTALL_RPATH_USE_LINK_PATH ON
    # No RUNPATH rewrite at install, so no padding of empty entries.
    BUILD_WITH_INSTALL_RPATH ON)
  # libgig-<name>.index.json beside the library, wherever its properties put it.
  set(index "$<TARGET_FILE_DIR:${P_NAME}>/$<TARGET_FILE_PREFIX:${P_NAME}>$<TARGET_FILE_BASE_NAME:${P_NAME}>.index.json")
  if(NOT P_NO_INDEX)
    if(TARGET gig::plugin_index)  # out of tree: the installed tool
      set(indexer gig::plugin_index)
      set(builtin "")
    else()                        # gig's own tree: its own plugins
      set(indexer gig_plugin_index)
      set(builtin --builtin)
      add_dependencies(${P_NAME} gig_plugin_index)
    endif()
    # The index is written when the library is linked: link again when the
    # tool changes (a new index format), so that no index is left stale.
    set_property(TARGET ${P_NAME} APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:${indexer}>)
    add_custom_command(TARGET ${P_NAME} POST_BUILD
      COMMAND $<TARGET_FILE:${indexer}> ${builtin} $<TARGET_FILE:${P_NAME}>
      COMMENT "Writing the plugin index of ${P_NAME}"
      VERBATIM)
  endif()
  if(NOT P_NO_INSTALL)
    install(TARGETS ${P_NAME} LIBRARY DESTINATION ${GIG_PLUGIN_INSTALL_DIR})
    if(NOT P_NO_INDEX)
      install(FILES "${index}" DESTINATION ${GIG_PLUGIN_INSTALL_DIR})
    endif()
  endif()
  set_property(GLOBAL APPEND PROPERTY GIG_PLUGIN_TARGETS ${P_NAME})
endfunction()
