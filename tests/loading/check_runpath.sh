#!/usr/bin/env bash
# Checks the RUNPATH (and RPATH) of every ELF file under the given folders:
# every entry must be an absolute folder or one relative to $ORIGIN. The
# dynamic loader reads an empty entry, or a relative one, against the working
# directory, so a library dropped there would be loaded into gig.
#
# Usage: check_runpath.sh [--expect FILE_NAME]... FOLDER...
# Each --expect names a file that must be among the ELF files checked (so
# that the check cannot pass on a tree that lacks them).
set -euo pipefail
expect=()
while [ "${1:-}" = "--expect" ]; do expect+=("$2"); shift 2; done
[ $# -gt 0 ] || { echo "usage: $0 [--expect NAME]... FOLDER..." >&2; exit 2; }

checked=() bad=0
while IFS= read -r -d '' file; do
  [ "$(head -c 4 "$file" | od -An -tx1 | tr -d ' \n')" = "7f454c46" ] || continue
  checked+=("$(basename "$file")")
  # "Library runpath: [a:b]" / "Library rpath: [a:b]"
  while IFS= read -r paths; do
    # `read -a` drops one trailing empty field: the ':' added keeps a real one.
    IFS=: read -r -a entries <<< "$paths:"
    for entry in "${entries[@]}"; do
      case "$entry" in
        /*|'$ORIGIN'|'$ORIGIN/'*|'${ORIGIN}'|'${ORIGIN}/'*) ;;
        *) echo "$file: RUNPATH [$paths] has the entry '$entry'" \
                "(empty or relative: read against the working directory)"; bad=1 ;;
      esac
    done
  done < <(readelf -d "$file" | sed -n 's/.*Library r\(un\)\{0,1\}path: \[\(.*\)\]$/\2/p')
done < <(find "$@" -name CMakeFiles -prune -o -type f \( -name '*.so*' -o -perm -u+x \) -print0)

for name in "${expect[@]}"; do
  printf '%s\n' "${checked[@]}" | grep -qxF "$name" || { echo "no ELF file $name found in $*"; bad=1; }
done
echo "checked the RUNPATH of ${#checked[@]} ELF files"
exit $bad
