cmake_minimum_required(VERSION 3.25)
project(gig VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GIG_BUILD_TESTS "Build the test suite" ON)
option(GIG_BUILD_BENCH "Build the benchmarks" ON)
option(GIG_BUILD_FUZZERS "Build the libFuzzer targets (clang; see fuzz/)" OFF)

# A sanitizer build (make test-sanitize, make test-tsan): every target of the
# tree, plugins included, built with -fsanitize=<list> (address,undefined or
# thread; the two cannot be combined) at -O1 with line tables (-g1: file and
# line in every report's stack, without the full debug information, which
# the reports do not need and which makes the build slower).
set(GIG_SANITIZE "" CACHE STRING "sanitizers to build with: address,undefined or thread (empty: none)")
if(GIG_SANITIZE)
  set(GIG_SANITIZE_FLAGS -fsanitize=${GIG_SANITIZE} -fno-omit-frame-pointer)
  if(GIG_SANITIZE MATCHES "undefined")
    list(APPEND GIG_SANITIZE_FLAGS -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(-O1 -g1 ${GIG_SANITIZE_FLAGS})
  add_link_options(-fsanitize=${GIG_SANITIZE})
endif()

if(GIG_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GIG_BUILD_FUZZERS needs clang (make fuzz uses clang++-14)")
  endif()
  # Coverage feedback from all of gig, plugins included; the fuzz targets
  # themselves link libFuzzer (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every dependency comes from Debian 12 packages (see .ci/install-deps).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Where built plugins go, so that the registry finds them in the build tree.
set(GIG_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/gig/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# RUNPATH: built files carry their install RUNPATH, entries relative to
# $ORIGIN that hold in both trees (bin/ beside lib/, plugins in
# lib/gig/plugins), so the install rewrites nothing. A RUNPATH CMake rewrites
# at install is padded with empty entries in the build tree, and the dynamic
# loader reads an empty entry as the working directory.
# tests/install/check_runpath.sh checks every ELF of both trees.
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")  # programs in bin/: tests, benchmarks
include(cmake/GigPlugin.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(games)
add_subdirectory(attackers)
add_subdirectory(events)
add_subdirectory(apps)
add_subdirectory(testing)
if(GIG_BUILD_TESTS)
  enable_testing()  # before python/, which registers its pytest suites
endif()
add_subdirectory(python)  # the Python module gig, when pybind11 is found
include(cmake/GigInstall.cmake)

if(GIG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
if(GIG_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# gig_runtime (make run): the gig program and every plugin, with what they
# link; not the tests, benchmarks or the Python module. The plugins are the
# ones gig_add_plugin recorded (the tests' own plugins take themselves off the
# list), so a plugin added later is in it without being named here.
get_property(gig_runtime_plugins GLOBAL PROPERTY GIG_PLUGIN_TARGETS)
add_custom_target(gig_runtime)
add_dependencies(gig_runtime gig ${gig_runtime_plugins})
