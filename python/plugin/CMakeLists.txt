# The python: plugin provider (docs/python.md): libgig-python.so, the plugin
# the registry indexes (no Python linked), and gig-python-bridge.so beside
# it, built like a Python extension (Python's symbols come from the process).
if(Python3_Development.Embed_FOUND)
  get_filename_component(gig_libpython "${Python3_LIBRARIES}" REALPATH)
else()
  set(gig_libpython "")
  message(STATUS "python: plugins: no libpython found; they will work only inside Python (gig.run)")
endif()
gig_add_plugin(NAME gig_python KIND provider SOURCES loader.cpp LIBS ${CMAKE_DL_LIBS})
target_compile_definitions(gig_python PRIVATE GIG_PYTHON_LIBRARY="${gig_libpython}")

add_library(gig_python_bridge MODULE
  provider.cpp interpreter.cpp python_class.cpp model_dict.cpp returned_details.cpp python_attacker.cpp
  python_network_attacker.cpp returned_items.cpp declared_action.cpp
  python_player.cpp ../src/convert.cpp ../src/link_indices.cpp)
target_include_directories(gig_python_bridge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(gig_python_bridge PRIVATE pybind11::module gig::framework gig_mas gig_jamming_impl)
# gig's own package, for plugins that import gig in the gig program: where
# it is from this library's folder, in the build tree and once installed.
file(RELATIVE_PATH package_from_build_plugins ${GIG_PLUGIN_OUTPUT_DIR} ${GIG_PYTHON_BUILD_DIR})
file(RELATIVE_PATH package_from_installed_plugins /prefix/${GIG_PLUGIN_INSTALL_DIR} /prefix/${GIG_PYTHON_INSTALL_DIR})
target_compile_definitions(gig_python_bridge PRIVATE
  GIG_PYTHON_PACKAGE_FROM_BUILD_PLUGINS="${package_from_build_plugins}"
  GIG_PYTHON_PACKAGE_FROM_INSTALLED_PLUGINS="${package_from_installed_plugins}")
set_target_properties(gig_python_bridge PROPERTIES
  PREFIX ""
  OUTPUT_NAME gig-python-bridge
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${GIG_PLUGIN_OUTPUT_DIR}
  INSTALL_RPATH "$ORIGIN/../.."
  INSTALL_RPATH_USE_LINK_PATH ON
  BUILD_WITH_INSTALL_RPATH ON)
add_dependencies(gig_python gig_python_bridge)
install(TARGETS gig_python_bridge LIBRARY DESTINATION ${GIG_PLUGIN_INSTALL_DIR})
add_dependencies(gig_python_module gig_python)
