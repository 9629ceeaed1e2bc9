#!/usr/bin/env bash
# The set-up the tests of an installed gig share (ctest fixture
# installed_gig): gig installed once into a temporary prefix; with the
# installed gig, one project of each kind `gig new` writes, and an attacker
# project whose CMakeLists.txt lost its `LIBS gig::mas`; then one CMake
# project that holds them all and examples/out_of_tree_plugin, configured once
# against the prefix the way a user would (find_package(gig), gig_add_plugin)
# and built once, its targets in parallel (docs/performance.md, "Set-up and
# test time": compiling them is almost all of the time).
#
# The tests read it: templates_test.sh (the gig new projects: their tests,
# their configs, the one that must not link) and out_of_tree_test.sh (the
# example, the installed package, the moved prefix).
#
# Usage: projects_setup.sh <gig build dir> <gig source dir>
#        [<C++ compiler> [<compiler launcher> [<sanitizer flags>]]]
# Works in <gig build dir>/tests/install/projects, emptied first: a fixed
# folder, so that a compiler cache sees the same paths every time. There:
#   prefix/                   the installed gig
#   src/<project>/            the projects gig new wrote; src/CMakeLists.txt holds them
#   build/<project>/          each one's build folder, its plugins in lib/gig/plugins
#   build/out-of-tree/        the example's
set -euo pipefail
build=$1 source=$2 cxx=${3:-} launcher=${4:-} sanitize=${5:-}
source "$(dirname "$0")/against_installed_gig.sh"

work=$(projects_folder "$build")
rm -rf "$work"
mkdir -p "$work/src"
prefix=$work/prefix
gig=$prefix/bin/gig

step "install gig into $prefix"
install_gig "$prefix"

step "gig new: one project of each kind, and no-libs"
kinds=$(template_kinds)
for kind in $kinds; do
  (cd "$work/src" && "$gig" new "$kind" "my-$kind" > /dev/null)
done
# An attacker that lost `LIBS gig::mas` (templates_test.sh builds it, to fail).
(cd "$work/src" && "$gig" new attacker no-libs > /dev/null)
grep -q "LIBS gig::mas)" "$work/src/no-libs/CMakeLists.txt" || { echo "no LIBS line to remove"; exit 1; }
sed -i '/LIBS gig::mas)/d; s|SOURCES src/no_libs.cpp$|SOURCES src/no_libs.cpp)|' "$work/src/no-libs/CMakeLists.txt"
ls "$work/src"

# One project of them all. Each keeps its own CMakeLists.txt as written (its
# project(), find_package(gig), gig_add_plugin, tests), its own build folder
# and its own plugin folder, <its build folder>/lib/gig/plugins, where
# gig_add_plugin puts them when it is built alone (the default would be one
# folder for all, <top build folder>/lib/gig/plugins).
{
  echo "cmake_minimum_required(VERSION 3.25)"
  echo "project(gig_installed_projects LANGUAGES CXX)"
  echo "enable_testing()"
  add() {  # add <source folder> <build folder name> [EXCLUDE_FROM_ALL]
    echo "set(GIG_PLUGIN_OUTPUT_DIR \${CMAKE_BINARY_DIR}/$2/lib/gig/plugins)"
    echo "add_subdirectory($1 $2 ${3:-})"
  }
  add "$source/examples/out_of_tree_plugin" out-of-tree
  for kind in $kinds; do add "my-$kind" "my-$kind"; done
  # Built on its own, by its target, without its conformance test.
  echo "set(BUILD_TESTING OFF)"
  add no-libs no-libs EXCLUDE_FROM_ALL
} > "$work/src/CMakeLists.txt"

step "configure and build them against the prefix, once"
configure_project "$work/src" "$work/build" "$prefix"
echo "configured ($SECONDS s)"
build_project "$work/build"
echo "built ($SECONDS s)"
