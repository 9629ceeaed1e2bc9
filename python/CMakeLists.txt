# The Python module gig (pybind11) and the python: plugin provider. Optional:
# without pybind11 or Python's headers gig builds without them and says so.
#
# The interpreter: Python3_EXECUTABLE when given; else Debian's /usr/bin/python3
# first (a python3 earlier on PATH, e.g. a pyenv shim, may lack NumPy), found
# by location rather than by version. The tests run that same interpreter.
option(GIG_BUILD_PYTHON "build the Python module gig when pybind11 and Python 3 are found" ON)
if(NOT GIG_BUILD_PYTHON)
  message(STATUS "Python module gig: off (GIG_BUILD_PYTHON=OFF)")
  return()
endif()
if(GIG_SANITIZE OR GIG_BUILD_FUZZERS)
  # An instrumented extension cannot be loaded into an uninstrumented python3.
  message(STATUS "Python module gig: not built in sanitizer and fuzzing builds")
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(Python3_FIND_STRATEGY LOCATION)
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module OPTIONAL_COMPONENTS Development.Embed)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module gig: not built (needs Python 3 with its headers and pybind11: "
                 "Debian python3-dev pybind11-dev, see .ci/install-deps)")
  return()
endif()
message(STATUS "Python module gig: built for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# Where `cmake --install` puts the package: the prefix's site folder of this
# Python (dist-packages on Debian), relative to the prefix.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(site_folder dist-packages)
else()
  set(site_folder site-packages)
endif()
set(GIG_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site_folder}"
  CACHE STRING "where cmake --install puts the Python package gig (relative to the prefix)")

# The package in the build tree: build/python/gig (PYTHONPATH=build/python).
set(GIG_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
file(GLOB gig_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gig/*.py)
foreach(source ${gig_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${GIG_PYTHON_BUILD_DIR}/gig/${name} COPYONLY)
endforeach()

pybind11_add_module(gig_python_module MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/convert.cpp src/link_indices.cpp src/document.cpp src/run_binding.cpp
  src/mas_binding.cpp)
target_link_libraries(gig_python_module PRIVATE gig::framework gig_mas gig_jamming_impl)
# libgig.so from both trees without a rewrite at install: build/python/gig
# -> build/lib, and <prefix>/<GIG_PYTHON_INSTALL_DIR>/gig -> <prefix>/<libdir>.
file(RELATIVE_PATH to_libdir /prefix/${GIG_PYTHON_INSTALL_DIR}/gig /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(gig_python_module PROPERTIES
  OUTPUT_NAME _gig
  LIBRARY_OUTPUT_DIRECTORY ${GIG_PYTHON_BUILD_DIR}/gig
  BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH "$ORIGIN/../../lib;$ORIGIN/${to_libdir}")
# A run needs the plugins built.
add_dependencies(gig_python_module gig gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity
  gig_jamming gig_events)
install(TARGETS gig_python_module LIBRARY DESTINATION ${GIG_PYTHON_INSTALL_DIR}/gig)
install(FILES ${gig_python_sources} DESTINATION ${GIG_PYTHON_INSTALL_DIR}/gig)

add_subdirectory(plugin)

# The pytest suites as one pytest session (one ctest entry), as a user runs
# them: tests that share the session's fixtures must leave them as they found
# them. The interpreter found above and the build tree's package. Its COST
# starts it first, beside the C++ tests, so that it does not end the run alone.
if(GIG_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, networkx, scipy"
    RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
  if(missing)
    message(WARNING "Python tests not registered: ${Python3_EXECUTABLE} lacks pytest, numpy, "
                    "networkx or scipy (Debian python3-pytest python3-numpy python3-networkx python3-scipy)")
  else()
    add_test(NAME Python.suite
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(Python.suite PROPERTIES
      TIMEOUT 600
      COST 10000
      ENVIRONMENT "PYTHONPATH=${GIG_PYTHON_BUILD_DIR};GIG_PLUGIN_PATH=;GIG_BINARY_DIR=${CMAKE_BINARY_DIR};GIG_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  endif()
endif()
