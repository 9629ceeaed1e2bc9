#!/usr/bin/env bash
# make fuzz: runs every fuzz target for a bounded time.
#
# Usage: fuzz/run.sh <fuzz build dir> <seconds per target> [target...]
# (targets: config run_json; default both)
#
# Each target's working corpus, <build>/fuzz/corpus/<target>, is kept between
# runs and seeded every time from the examples (config), from the run.json
# files in fuzz/corpus/run_json and tests/integration/data (run_json), and
# from the target's kept regressions. Crashing inputs are written to
# <build>/fuzz/crashes/<target>/; the run fails when there is one (see
# docs/reliability.md for what to do with it).
set -euo pipefail
build=$(cd "$1" && pwd) seconds=$2
shift 2
targets=${*:-config run_json}
source=$(cd "$(dirname "$0")/.." && pwd)
status=0
for target in $targets; do
  corpus=$build/fuzz/corpus/$target crashes=$build/fuzz/crashes/$target
  mkdir -p "$corpus" "$crashes"
  # Seeds, named after their path so that examples of the same name differ.
  seed() { for f in "$@"; do [ -f "$f" ] && cp "$f" "$corpus/seed-$(echo "${f#"$source"/}" | tr / _)"; done; true; }
  case $target in
    config) seed $(find "$source/examples" -name '*.yaml') ;;
    run_json) seed "$source"/fuzz/corpus/run_json/* "$source"/tests/integration/data/*.run.json ;;
  esac
  seed "$source"/fuzz/regressions/$target/*
  before=$(find "$crashes" -type f | wc -l)
  echo "== fuzz $target for $seconds s (corpus $corpus)"
  # -fork with -ignore_crashes: one crash does not end the run, so that one
  # run reports every kind of crash it meets.
  # The outer timeout (process group, then SIGKILL) bounds the run when a job
  # deadlocks: libFuzzer's -timeout handler allocates, and a timeout that
  # fires inside ASan's allocator waits for its lock for ever (seen once: a
  # job stuck for 20 min, which the fork-mode parent waited for).
  GIG_PLUGIN_PATH= timeout -k 10 $((seconds + 60)) "$build/bin/gig_fuzz_$target" "$corpus" \
    -dict="$source/fuzz/$target.dict" -max_total_time="$seconds" -max_len=16384 \
    -timeout=20 -rss_limit_mb=4096 -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -artifact_prefix="$crashes/" > "$build/fuzz/$target.log" 2>&1 || true
  grep -E '^#[0-9]+: cov' "$build/fuzz/$target.log" | tail -1 || true
  after=$(find "$crashes" -type f | wc -l)
  echo "   $((after - before)) new crashing inputs, $after in $crashes (log: $build/fuzz/$target.log)"
  [ "$after" -eq 0 ] || status=1
done
exit $status
