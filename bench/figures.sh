#!/usr/bin/env bash
# Prints the performance figures the README reports, as a Markdown table, from the Google
# Benchmark executables and timed `whirl` runs of the shipped cases.
#
# Usage: bench/figures.sh [--long] [BUILD_DIR]   (default: build; configured with WHIRL_BUILD_BENCH=ON)
# Takes about 10 minutes on 2 cores; --long adds the full-length run-ups of issue #4 (the
# Laval rotor's 12 s with Reynolds films and the turbocharger's 10 s: about 20 minutes more).
# Run it on an otherwise idle machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
long=false
if [[ ${1:-} == --long ]]; then long=true; shift; fi
build=${1:-$root/build}
whirl=$build/src/cli/whirl
[[ -x $whirl && -x $build/bench/reynolds_bench ]] || {
  echo "figures: build with benchmarks first: cmake -S . -B build -DWHIRL_BUILD_BENCH=ON && cmake --build build" >&2
  exit 2
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

row() { printf '| %s | %s |\n' "$1" "$2"; }
# Wall seconds of one command (its output discarded).
wall() {
  local start ms
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1 || true
  ms=$((($(date +%s%N) - start) / 1000000))
  printf '%d.%02d s' $((ms / 1000)) $((ms % 1000 / 10))
}
# Real time of the benchmarks matching a filter: "name time unit" per line.
bench() {
  "$build/bench/$1" --benchmark_filter="$2" --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR > 1 { gsub(/"/, "", $1); printf "%s %.3g %s\n", $1, $3, $5 }'
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%F)"
echo
echo '| figure | value |'
echo '|---|---|'
while read -r name time unit; do row "Reynolds solve $name" "$time $unit"; done \
  < <(bench reynolds_bench 'BM_ReynoldsSolve/[0-4]/0/[12]/1$')
while read -r name time unit; do row "film force + Jacobian $name" "$time $unit"; done \
  < <(bench reynolds_bench 'BM_ReynoldsForceAndJacobian')
while read -r name time unit; do row "whirl bearing, 20 speeds: $name" "$time $unit"; done \
  < <(bench bearing_bench 'BM_Bearing')
while read -r name time unit; do row "rotor $name" "$time $unit"; done \
  < <(bench modal_bench 'BM_Assembly|BM_ModalDense/99|BM_ModalSparse/(99|999)|BM_Campbell100Speeds')

while read -r name time unit; do row "one whirl cycle, Laval, 300 Hz: $name" "$time $unit"; done \
  < <(bench cycles_bench 'BM_LavalCycle')
# Two tasks per loop on 1 or 2 threads (threads/work): the run-up's bearing hand-off.
while read -r name time unit; do row "task team, two tasks: $name" "$time $unit"; done \
  < <(bench task_team_bench 'BM_TaskTeamTwoTasks')

laval=$root/cases/laval_circular.toml
turbo=$root/cases/turbocharger_frb_circular.toml
row "Campbell, Laval, Reynolds 48x12, 100 speeds, 1 thread" "$(wall "$whirl" campbell "$laval" --quiet)"
row "Campbell, Laval, Reynolds 48x12, 100 speeds, 2 threads" "$(wall "$whirl" campbell "$laval" --quiet --threads 2)"
row "Campbell, turbocharger, 4 Reynolds films, 100 speeds, 2 threads" "$(wall "$whirl" campbell "$turbo" --quiet --threads 2)"
# Below the onset only: above it the 0.5 s settling integrates into the oil whip.
row "Campbell, Laval, transient steady state (0.5 s), 20 speeds 50-200 Hz, 2 threads" \
  "$(wall "$whirl" campbell "$laval" --quiet --threads 2 --set campbell.linearize_about=transient --set 'campbell.speeds={from=50,to=200,count=20}')"
short=(--set bearings.0.film.model=short --set bearings.1.film.model=short
       --set bearings.0.film.cavitation=gumbel --set bearings.1.film.cavitation=gumbel)
row "run-up, Laval, short films, 0-4.2 s (through the onset)" \
  "$(wall "$whirl" runup "$laval" --quiet --set runup.duration=4.2 "${short[@]}")"
row "run-up, Laval, short films, 0-12 s (the whole ramp, massless journals)" \
  "$(wall "$whirl" runup "$laval" --quiet --set runup.duration=12 "${short[@]}")"
for threads in 1 2; do
  row "run-up, turbocharger, 4 Reynolds films, first 0.2 s (at 20 000 rpm), $threads thread(s)" \
    "$(wall "$whirl" runup "$turbo" --quiet --set runup.duration=0.2 --threads $threads)"
  row "run-up, Laval, Reynolds 48x12 smooth, 0-4.2 s (through the onset), $threads thread(s)" \
    "$(wall "$whirl" runup "$laval" --quiet --set runup.duration=4.2 --threads $threads)"
done
row "verify, Laval (CI settings: 23 speeds, run-up to 4.2 s)" \
  "$(wall "$whirl" verify "$laval" --quiet --set 'campbell.speeds={from=50,to=600,count=23}' --set runup.duration=4.2)"
if $long; then
  # Wall seconds of one run-up, with its status, steps and error-test failures (its JSON).
  runup_cost() {
    local start ms
    start=$(date +%s%N)
    "$whirl" runup "$@" --quiet --json > "$work/runup.json" 2>/dev/null || true
    ms=$((($(date +%s%N) - start) / 1000000))
    python3 -c 'import json, sys
d = json.load(open(sys.argv[1])); s = d["statistics"]
print("%s to %g s, %.0f s wall, %d steps, %d error-test failures" % (d["status"],
      d["end_time_s"], int(sys.argv[2]) / 1000, s["steps"], s["error_test_failures"]))' \
      "$work/runup.json" "$ms"
  }
  for threads in 1 2; do
    row "run-up, Laval, Reynolds 48x12 gap grid smooth, 0-12 s (the whole ramp), $threads thread(s)" \
      "$(runup_cost "$laval" --set runup.duration=12 --threads $threads)"
  done
  row "run-up, turbocharger, 4 Reynolds films, 0-10 s (20 000 -> 130 000 rpm)" \
    "$(runup_cost "$turbo")"
fi
