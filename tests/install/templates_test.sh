#!/usr/bin/env bash
# `gig new` as a user runs it, on the projects projects_setup.sh wrote with
# the installed gig and built against the install prefix (find_package(gig),
# gig_add_plugin): for each kind, no placeholder is left and the source marks
# the place for the logic; its plugin library was built with its index; its
# own tests pass (its conformance test and its config run by the installed
# gig); its config runs with the installed gig as its README says. Then the
# attacker project whose CMakeLists.txt lost its `LIBS gig::mas` must fail to
# link (gig_add_plugin links with -z defs), naming a symbol of gig::mas.
#
# Usage: templates_test.sh <gig build dir> (after projects_setup.sh)
set -euo pipefail
build=$1
source "$(dirname "$0")/against_installed_gig.sh"

work=$(projects_folder "$build")
prefix=$work/prefix
gig=$prefix/bin/gig
[ -x "$gig" ] && [ -d "$work/build" ] || { echo "no installed gig and projects in $work: run projects_setup.sh first"; exit 1; }

kinds=$(template_kinds)
for kind in $kinds; do
  name=my-$kind
  project=$work/src/$name
  binary=$work/build/$name
  step "$name"
  if grep -rqE '@[A-Z_]+@' "$project"; then echo "a placeholder is left in $project"; exit 1; fi
  grep -q "YOUR LOGIC" "$project"/src/*.cpp || { echo "$project/src marks no place for the logic"; exit 1; }

  plugins=$binary/lib/gig/plugins
  [ -f "$plugins/libgig-$name.so" ] && [ -f "$plugins/libgig-$name.index.json" ] ||
    { echo "$name: no plugin library with its index in $plugins"; ls -l "$plugins"; exit 1; }

  # Its own tests: the conformance test and its config run by the installed gig.
  ctest --test-dir "$binary" --output-on-failure | tee "$binary.ctest.log"
  grep -q "100% tests passed, 0 tests failed out of 2" "$binary.ctest.log" ||
    { echo "$name: expected its 2 tests to pass"; exit 1; }

  # Its config, as the README says to run it.
  GIG_PLUGIN_PATH="$plugins" "$gig" run "$project/config.yaml" -o "$binary/out-readme" -q
  grep -q "\"$name" "$binary/out-readme/run.json" || { echo "$name: run.json does not name it"; exit 1; }
  echo "ran ($SECONDS s)"
done

step "an attacker without LIBS gig::mas fails to link, naming a gig::mas symbol"
! grep -q "LIBS gig::mas" "$work/src/no-libs/CMakeLists.txt" || { echo "no-libs still links gig::mas"; exit 1; }
log=$work/build/no-libs.build.log
if cmake --build "$work/build" --target no-libs > "$log" 2>&1; then
  echo "the plugin linked without gig::mas: -z defs is not in effect"
  exit 1
fi
grep -E "undefined reference to .gig::mas::" "$log" ||
  { cat "$log"; echo "the link error names no gig::mas symbol"; exit 1; }
[ ! -e "$work/build/no-libs/lib/gig/plugins/libgig-no-libs.so" ] || { echo "a library was left"; exit 1; }
echo "done ($SECONDS s)"
