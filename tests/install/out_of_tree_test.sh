#!/usr/bin/env bash
# gig as a user gets it: examples/out_of_tree_plugin, built against a
# temporary install with a separate CMake invocation (projects_setup.sh);
# the installed package's kit targets; the example's plugins (their exports,
# indexes, RUNPATHs) and conformance tests; then the prefix moved (the
# installed files find each other relatively) and the example's configs run
# with the installed gig, its plugins found through GIG_PLUGIN_PATH.
#
# Usage: out_of_tree_test.sh <gig build dir> <gig source dir> <run checker>
# (after projects_setup.sh; run after templates_test.sh, which uses the
# prefix this test moves).
set -euo pipefail
build=$1 source=$2 checker=$3
source "$(dirname "$0")/against_installed_gig.sh"

work=$(projects_folder "$build")
[ -x "$work/prefix/bin/gig" ] && [ -d "$work/build/out-of-tree" ] ||
  { echo "no installed gig and example in $work: run projects_setup.sh first"; exit 1; }

step "the exported kit targets: gig::testing links libgig only, each family's kit its family"
targets=$(cat "$work"/prefix/lib*/cmake/gig/gigTargets.cmake)
links_of() {  # the INTERFACE_LINK_LIBRARIES of exported target $1
  awk -v t="set_target_properties($1 PROPERTIES" '
    index($0, t) == 1 { inside = 1; next }
    inside && /^\)/ { exit }
    inside && /INTERFACE_LINK_LIBRARIES/ { sub(/.*INTERFACE_LINK_LIBRARIES "/, ""); sub(/"$/, ""); print }
  ' <<< "$targets"
}
for expected in "gig::testing=gig::framework" "gig::testing_mas=gig::testing;gig::mas" \
                "gig::testing_markets=gig::testing;gig::markets" \
                "gig::testing_finite=gig::testing;gig::finite"; do
  target=${expected%%=*}
  got=$(links_of "$target")
  [ "$got" = "${expected#*=}" ] || { echo "$target links '$got', expected '${expected#*=}'"; exit 1; }
  echo "$target links $got"
done

step "the example's plugins"
example=$work/build/out-of-tree
plugins=$example/lib/gig/plugins
for f in libgig-random-jammer.so libgig-huddle.so libgig-logit.so; do
  [ -f "$plugins/$f" ] || { echo "missing $plugins/$f"; exit 1; }
  # Hidden visibility: the manifest symbols are its only exported functions
  # of its own (the standard library's templates are default-visible anyway).
  exported=$(nm -D --defined-only "$plugins/$f" | awk '$2 == "T" {print $3}' | sort | tr '\n' ' ')
  [ "$exported" = "gig_plugin_abi gig_plugin_kinds gig_plugin_manifest " ] ||
    { echo "$f exports: $exported"; exit 1; }
  # gig_add_plugin of the installed package wrote its index beside it.
  index=$plugins/${f%.so}.index.json
  [ -f "$index" ] || { echo "missing $index"; exit 1; }
done
# Built out of tree, too: no RUNPATH entry read against the working directory.
bash "$source/tests/loading/check_runpath.sh" \
  --expect libgig-random-jammer.so --expect libgig-huddle.so --expect libgig-logit.so "$plugins"

step "the example's conformance tests"
ctest --test-dir "$example" --output-on-failure

step "move the prefix; the installed gig finds its libraries and plugins"
rm -rf "$work/moved"
mv "$work/prefix" "$work/moved"
trap 'mv "$work/moved" "$work/prefix"' EXIT  # back where the projects were built against it
prefix=$work/moved
gig=$prefix/bin/gig
listing=$(GIG_PLUGIN_PATH="$plugins" "$gig" plugins 2>&1)
echo "$listing"
for name in random-jammer huddle logit csdp mas-connectivity jamming-exact nash finite; do
  grep -q "^$name " <<< "$listing" || { echo "gig plugins does not list $name"; exit 1; }
done
if grep -q "warning" <<< "$listing"; then echo "gig plugins warned"; exit 1; fi
GIG_PLUGIN_PATH="$plugins" "$gig" plugins random-jammer

step "GIG_PLUGIN_PATH comes before installed plugins that are not gig's own, never before gig's"
# An older copy of the jammer installed into the prefix's plugin folder is
# replaced by the one on GIG_PLUGIN_PATH, with a warning; a copy of gig's own
# csdp on GIG_PLUGIN_PATH is shadowed by gig's.
installed=$prefix/lib/gig/plugins
cp "$plugins/libgig-random-jammer.so" "$plugins/libgig-random-jammer.index.json" "$installed/"
mkdir -p "$work/impostor"
cp "$installed/libgig-csdp.so" "$installed/libgig-csdp.index.json" "$work/impostor/"
listing=$(GIG_PLUGIN_PATH="$plugins:$work/impostor" "$gig" plugins 2>&1)
grep -q "random-jammer' in $plugins/libgig-random-jammer.so (GIG_PLUGIN_PATH) takes the place of the installed $installed/libgig-random-jammer.so" <<< "$listing" ||
  { echo "$listing"; echo "no warning that GIG_PLUGIN_PATH replaced the installed jammer"; exit 1; }
grep -q "csdp' in $work/impostor/libgig-csdp.so is shadowed by $installed/libgig-csdp.so" <<< "$listing" ||
  { echo "$listing"; echo "gig's own csdp was not kept"; exit 1; }
described=$(GIG_PLUGIN_PATH="$plugins:$work/impostor" "$gig" plugins random-jammer 2>&1)
grep -q "$plugins/libgig-random-jammer.so" <<< "$described" ||
  { echo "$described"; echo "random-jammer does not come from GIG_PLUGIN_PATH"; exit 1; }
rm "$installed/libgig-random-jammer.so" "$installed/libgig-random-jammer.index.json"

step "the installed documentation and examples"
for f in share/doc/gig/README.md share/doc/gig/plugin_guide.md share/doc/gig/config.md \
         share/gig/examples/paper/case1.yaml share/gig/examples/out_of_tree_plugin/config.yaml; do
  [ -f "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done

step "run the example's config, as installed, with the installed gig"
GIG_PLUGIN_PATH="$plugins" "$gig" run "$prefix/share/gig/examples/out_of_tree_plugin/config.yaml" \
  -o "$work/out"
"$checker" "$work/out/run.json" "$plugins" "$prefix"

step "run the finite family's example with the installed gig"
# Matching pennies between logit players: by symmetry the only logit QRE is
# both uniform, the Nash equilibrium, so the run converges with NashConv 0.
summary=$(GIG_PLUGIN_PATH="$plugins" "$gig" run "$source/examples/out_of_tree_plugin/finite_config.yaml" \
  -o "$work/out-finite" -q)
echo "$summary"
grep -q "(converged)" <<< "$summary" || { echo "the logit run did not converge"; exit 1; }
# From its non-uniform start it took steps to get there.
steps=$(sed -n 's/^steps: \([0-9]*\) .*/\1/p' <<< "$summary")
[ "$steps" -gt 5 ] || { echo "the logit run took only $steps steps from its start"; exit 1; }
grep -q "^final nash_conv: 0.000000$" <<< "$summary" || { echo "NashConv is not 0"; exit 1; }
