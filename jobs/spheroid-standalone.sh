#!/usr/bin/env bash
# Standalone spheroid dynamics with reconnections (docs/design/reconnections.md): an R = 4.77 spheroid,
# s0 = 5.0 (solid-like) and 5.8 (fluid-like), overdamped dt = 0.005 for T t0, seeds 1..M.
# Writes $out/s<s0>-seed<k>.h5 (time series: E_VM, mean shape index, cumulative I->H, H->I,
# rejected, reversals, distinct neighbour changes) and a log with one progress line per t0; then
# the table ($out/table.md) and figure ($out/spheroid-standalone.png, .pdf) of
# analysis/spheroid_standalone.py; to refresh the committed figure:
# analysis/spheroid_standalone.py $out docs/figures/spheroid-standalone.png.
# Usage: jobs/spheroid-standalone.sh [T=600] [M=3] [workers=2] [first_seed=1] (seeds first..first+M-1)
# Environment: SPHEROFIBER_SPHEROID (executable, default build/app/spherofiber-spheroid),
# SPHEROID_OUT (output directory, default runs/spheroid-standalone).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
time=${1:-600}
seeds=${2:-3}
workers=${3:-2}
first=${4:-1}
export exe=${SPHEROFIBER_SPHEROID:-build/app/spherofiber-spheroid} out=${SPHEROID_OUT:-runs/spheroid-standalone} time
mkdir -p "$out"

one_run() { # s0 seed; a finished run (its .h5 exists) is skipped, a failed one reported
  [[ -f "$out/s$1-seed$2.h5" ]] && return 0
  OMP_NUM_THREADS=1 "$exe" -spheroid_radius 4.77 -spheroid_s0 "$1" -pretreat_time "$time" -seed "$2" \
    -reconnect_threshold 0.02 -pretreat_reconnect_interval 10 -pretreat_record_interval 1 \
    -output "$out/s$1-seed$2.h5" > "$out/s$1-seed$2.log" 2>&1 || { echo "FAILED: s0 = $1, seed $2 (see $out/s$1-seed$2.log)"; return 0; }
}
export -f one_run
for ((k = first; k < first + seeds; ++k)); do
  for s0 in 5.0 5.8; do echo "$s0 $k"; done
done | xargs -P "$workers" -L 1 bash -c 'one_run "$0" "$1" && echo "done: s0 = $0, seed $1"'
/usr/bin/python3 analysis/spheroid_standalone.py "$out" "$out/spheroid-standalone.png" | tee "$out/table.md"
