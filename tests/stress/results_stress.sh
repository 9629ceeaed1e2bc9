#!/usr/bin/env bash
# Stress test of `gig run`'s results on disk: KILLS runs killed at random
# times (SIGKILL or SIGTERM, half of the folders holding an earlier result),
# and PAIRS pairs of runs started together into one folder. Afterwards every
# folder must hold either nothing or a whole, matching, parseable pair, and
# no temporary file (checked by CHECKER, tests/stress/check_results.cpp).
#
#   results_stress.sh GIG CHECKER CONFIG [KILLS [PAIRS [WORKDIR]]]
set -u
gig=$1 checker=$2 config=$3 kills=${4:-100} pairs=${5:-50}
work=${6:-$(mktemp -d /tmp/gig-stress.XXXXXX)}
mkdir -p "$work"
export GIG_PLUGIN_PATH=

# How long a run takes here, to spread the kills over it (and its writing).
start=$(date +%s%N)
"$gig" run "$config" -q -o "$work/probe" > /dev/null || { echo "probe run failed"; exit 1; }
run_ms=$(( ($(date +%s%N) - start) / 1000000 ))
rm -rf "$work/probe"

sigkill=0 sigterm=0 finished=0 exit130=0 exit143=0
folders=()
for ((i = 0; i < kills; ++i)); do
  dir="$work/kill$i"
  folders+=("$dir")
  if ((i % 2)); then "$gig" run "$config" -q -o "$dir" --set game.schedule.max_steps=3 > /dev/null; fi
  "$gig" run "$config" -q -o "$dir" > /dev/null 2>&1 &
  pid=$!
  delay_ms=$((RANDOM % (run_ms + run_ms / 5 + 1)))
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  if ((RANDOM % 2)); then sig=KILL; ((++sigkill)); else sig=TERM; ((++sigterm)); fi
  kill -s "$sig" "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  case $? in
    0) ((++finished)) ;;
    130) ((++exit130)) ;;
    143) ((++exit143)) ;;
  esac
done

pair_both_ok=0 pair_one_locked=0 pair_other=0
for ((j = 0; j < pairs; ++j)); do
  dir="$work/pair$j"
  folders+=("$dir")
  "$gig" run "$config" -q -o "$dir" > "$work/pair$j.a.log" 2>&1 &
  a=$!
  "$gig" run "$config" -q -o "$dir" > "$work/pair$j.b.log" 2>&1 &
  b=$!
  wait "$a"; sa=$?
  wait "$b"; sb=$?
  if ((sa == 0 && sb == 0)); then
    ((++pair_both_ok))
  elif { ((sa == 0 && sb == 2)) || ((sa == 2 && sb == 0)); } && grep -q "in use by another gig run (PID" "$work/pair$j".?.log; then
    ((++pair_one_locked))
  else
    ((++pair_other)); echo "pair $j: exit statuses $sa and $sb"; cat "$work/pair$j".?.log
  fi
done
rm -f "$work"/pair*.log

echo "kills: $kills ($sigkill SIGKILL, $sigterm SIGTERM; a run takes ~${run_ms} ms here):" \
     "$finished finished first, $exit130 exited 130, $exit143 exited 143"
echo "pairs: $pairs: $pair_one_locked with one refused (exit 2, folder in use), $pair_both_ok one after the other," \
     "$pair_other otherwise"
"$checker" "${folders[@]}"
status=$?
((pair_other == 0)) || status=1
if ((status == 0)); then rm -rf "$work"; fi
exit $status
