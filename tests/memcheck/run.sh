#!/usr/bin/env bash
# valgrind memcheck over the paper's cases, each with every jammer as the
# anticipated and assessed follower: reads of uninitialised memory (which
# AddressSanitizer cannot see), invalid reads and writes, and leaks of
# definitely lost blocks. Any error fails the run (docs/reliability.md,
# "Memcheck"). Usage: run.sh BUILD_DIR [STEPS]
set -euo pipefail
build=${1:?usage: run.sh BUILD_DIR [STEPS]}
steps=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gig="$build/bin/gig"
[ -x "$gig" ] || { echo "memcheck: no $gig (build first)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "memcheck: valgrind is not installed (Debian package valgrind)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# OpenBLAS's own threads and CPU probing are not gig's; one thread keeps the
# run deterministic and fast under valgrind.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
vg=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite
    --show-leak-kinds=definite --track-origins=yes --num-callers=30
    --suppressions="$here/system.supp" -q)

# Runs go JOBS at a time (MEMCHECK_JOBS, default 2: each run is one
# process on one core); each writes its verdict to a file, printed in order.
jobs=${MEMCHECK_JOBS:-2}
names=()
check() {  # name, then gig's arguments
  local name=$1; shift
  names+=("$name")
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  (
    log="$work/$name.log"
    if "${vg[@]}" --log-file="$log" "$gig" "$@" -o "$work/out-$name" --quiet >"$work/$name.stdout" 2>&1; then
      printf 'memcheck: %-40s clean\n' "$name" >"$work/$name.verdict"
    else
      status=$?
      # 3: some solves failed, which is a result, not a memory error.
      if [ "$status" -eq 3 ] && [ ! -s "$log" ]; then
        printf 'memcheck: %-40s clean (exit 3)\n' "$name" >"$work/$name.verdict"
      else
        { printf 'memcheck: %-40s FAILED (exit %s)\n' "$name" "$status"
          cat "$log" "$work/$name.stdout" | head -120; } >"$work/$name.verdict"
        touch "$work/$name.failed"
      fi
    fi
  ) &
}

jammers=(jamming-exact jamming-greedy jamming-greedy-iterative)
for config in "$root"/examples/paper/*.yaml; do
  case_name=$(basename "$config" .yaml)
  for jammer in "${jammers[@]}"; do
    # An event must start within the run (the GPS spoofing cases attack from
    # step 9 or 35 on): such a case runs until its last event's first step.
    case_steps=$steps
    last_start=$(sed -n 's/^ *start: *\([0-9][0-9]*\).*/\1/p' "$config" | sort -n | tail -1)
    if [ -n "$last_start" ] && [ "$last_start" -gt "$case_steps" ]; then case_steps=$last_start; fi
    sets=(--set "game.schedule.max_steps=$case_steps")
    # Replace the plugin of every follower slot the case has (two players each).
    if grep -q "follower: {plugin:" "$config"; then
      sets+=(--set "game.players[0].anticipates.follower.plugin=$jammer"
             --set "game.players[1].anticipates.follower.plugin=$jammer")
    fi
    if grep -q "^assess:" "$config"; then sets+=(--set "assess.plugin=$jammer"); fi
    check "$case_name-$jammer" run "$config" "${sets[@]}"
  done
done
# Attacks beyond link cuts (examples/attacks: robots removed, cost budgets,
# random failures), and operators anticipating a robot attacker (the robot
# blocks of their programs).
for config in "$root"/examples/attacks/*.yaml; do
  check "attacks-$(basename "$config" .yaml)" run "$config" --set "game.schedule.max_steps=$steps"
done
check "attacks-node_case3-anticipating-node-exact" run "$root/examples/attacks/node_case3.yaml" \
  --set "game.schedule.max_steps=$steps" \
  --set "game.players[0].anticipates.follower={plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}" \
  --set "game.players[1].anticipates.follower={plugin: node-exact, budget: 1, protected_robots: [ugv.3, ugv.4]}"
wait
failures=0
for name in "${names[@]}"; do
  cat "$work/$name.verdict" 2>/dev/null || { echo "memcheck: $name: no verdict"; touch "$work/$name.failed"; }
  if [ -e "$work/$name.failed" ]; then failures=$((failures + 1)); fi
done
echo "memcheck: ${#names[@]} runs, $failures with errors"
[ "$failures" -eq 0 ]
