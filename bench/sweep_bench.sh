#!/usr/bin/env bash
# gig sweep's own cost: 40 case-1 points (examples/paper/case1.yaml, a
# max_move axis of 10 values × repeat 4), serial and over MPI ranks.
#   bench/sweep_bench.sh build/bin/gig [ranks...]
#   REPEAT=20 bench/sweep_bench.sh ...   (10 × 20 = 200 points)
# Prints, per mode, the wall time of the whole sweep, the sum of the points'
# own run times (run.json summary.wall_seconds) and the difference per point.
set -euo pipefail
gig=$(realpath "$1"); shift
ranks=("${@:-2}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root=$(cd "$(dirname "$0")/.." && pwd)
cat > "$work/s.yaml" <<YAML
config: $root/examples/paper/case1.yaml
set:
  game.players[0].max_move: [0.1, 0.12, 0.14, 0.16, 0.18, 0.2, 0.22, 0.24, 0.26, 0.28]
repeat: ${REPEAT:-4}
YAML
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
measure() {  # name, command...
  local name=$1; shift
  rm -rf "$work/out"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" "$work/s.yaml" -o "$work/out" -q > /dev/null
  t1=$(date +%s.%N)
  python3 - "$name" "$t0" "$t1" "$work/out/sweep.csv" <<'PY'
import csv, sys
name, t0, t1, path = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
rows = list(csv.DictReader(open(path)))
runs = sum(float(r["wall_seconds"]) for r in rows)
wall = t1 - t0
print(f"{name}: {len(rows)} points, sweep {wall:.3f} s, sum of runs {runs:.3f} s, "
      f"mean run {1000*runs/len(rows):.1f} ms, (sweep - runs)/point {1000*(wall-runs)/len(rows):.2f} ms")
PY
}
# An empty sweep of the same file costs the start-up and the check of every point.
measure serial "$gig" sweep
rm -rf "$work/out"; "$gig" sweep "$work/s.yaml" -o "$work/out" -q > /dev/null
t0=$(date +%s.%N); "$gig" sweep "$work/s.yaml" -o "$work/out" -q > /dev/null; t1=$(date +%s.%N)
echo "serial, all $((10 * ${REPEAT:-4})) done before (start-up, check of every point, tables): $(python3 -c "print(f'{$t1-$t0:.3f}')") s"
for k in "${ranks[@]}"; do
  measure "mpirun -np $k" mpirun -np "$k" --oversubscribe "$gig" sweep
done
