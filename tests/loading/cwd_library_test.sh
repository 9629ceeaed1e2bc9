#!/usr/bin/env bash
# No library is loaded from the working directory. A fake library, whose
# constructor writes a marker file, is copied into an otherwise empty working
# directory under the name of every library that gig, libgig and the plugins
# and their solver engines need (libyaml-cpp.so.0.7, libsdp.so.0, libgig.so,
# ...); then gig lists,
# describes, checks and runs from there. The marker must never appear, and the
# dynamic loader (LD_DEBUG=libs) must never try a file by a relative path: a
# fake it maps may fail the run before its constructor could write anything.
#
# Usage: cwd_library_test.sh <gig build dir> <fake library>
set -euo pipefail
build=$(cd "$1" && pwd) fake=$(realpath "$2")
gig=$build/bin/gig
work=$(mktemp -d "${TMPDIR:-/tmp}/gig-cwd-XXXXXX")
trap 'rm -rf "$work"' EXIT
marker=$work/marker

# The fake works: preloaded, it leaves the marker (else this test proves nothing).
GIG_TEST_CWD_MARKER=$marker LD_PRELOAD=$fake /bin/true
[ -s "$marker" ] || { echo "the fake library did not write its marker"; exit 1; }
rm -f "$marker"

# Every library needed, but the C and C++ runtime (a fake libc would only crash).
needed=$(for f in "$gig" "$build"/lib/*.so "$build"/lib/gig/plugins/*.so "$build"/lib/gig/engines/*.so; do
           readelf -d "$f" | sed -n 's/.*(NEEDED).*\[\(.*\)\]$/\1/p'
         done | sort -u | grep -vE '^(libc|libm|libstdc\+\+|libgcc_s|ld-linux.*|libpthread|libdl|librt)\.so')
for name in libyaml-cpp.so.0.7 libgig.so; do
  grep -qxF "$name" <<< "$needed" || { echo "$name is not among the needed libraries: $needed"; exit 1; }
done
mkdir "$work/cwd"
for name in $needed; do cp "$fake" "$work/cwd/$name"; done
echo "fakes in the working directory: $(echo $needed)"

cd "$work/cwd"
run() {
  echo "== gig $*"
  rm -f "$work"/lddebug.*
  env -u LD_LIBRARY_PATH -u LD_PRELOAD GIG_PLUGIN_PATH= GIG_TEST_CWD_MARKER="$marker" \
    LD_DEBUG=libs LD_DEBUG_OUTPUT="$work/lddebug" "$gig" "$@" > "$work/output" 2>&1 || true
  tail -3 "$work/output"
  if [ -e "$marker" ]; then echo "FAIL: gig $* loaded a library from the working directory"; exit 1; fi
  ls "$work"/lddebug.* > /dev/null || { echo "FAIL: LD_DEBUG wrote nothing"; exit 1; }
  if grep -h 'trying file=[^/]' "$work"/lddebug.*; then
    echo "FAIL: gig $* made the dynamic loader look in the working directory"; exit 1
  fi
}
run plugins
run plugins csdp
run plugins --check
run run -o "$work/out" --set game.schedule.max_steps=1
[ -f "$work/out/run.json" ] || { echo "FAIL: the run wrote no run.json"; exit 1; }
echo "no library was loaded from the working directory"
