#!/usr/bin/env bash
# Solid-fluid crossover of the 3D vertex model in a periodic bulk tissue (docs/design/reconnections.md,
# "Bulk tissue: the crossover"): a cube of L^3 cells, periodic in x, y and z, relaxed by overdamped
# dynamics with reconnections for T t0 at each s0 of the scan, seeds 1..M. Writes
# $out/s<s0>-seed<k>.h5 and .log, then the table ($out/table.md) and figure
# ($out/tissue-crossover.png, .pdf) through analysis/tissue_crossover.py; to refresh the committed
# figure: analysis/tissue_crossover.py $out docs/figures/tissue-crossover.png.
# Usage: jobs/tissue-crossover.sh [out=runs/tissue-crossover] [T=300] [M=3] [L=7] [workers=2]
# Environment: S0_VALUES (the scan), SPHEROFIBER_SPHEROID (executable).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
export out=${1:-runs/tissue-crossover} time=${2:-300} side=${4:-7}
seeds=${3:-3}
workers=${5:-2}
export exe=${SPHEROFIBER_SPHEROID:-build/app/spherofiber-spheroid}
s0_values=${S0_VALUES:-"5.0 5.1 5.2 5.3 5.35 5.38 5.4 5.42 5.45 5.5 5.6 5.7"}
mkdir -p "$out"

one_run() { # s0 seed; a finished run (its .h5 exists) is skipped
  [[ -f "$out/s$1-seed$2.h5" ]] && return 0
  OMP_NUM_THREADS=1 "$exe" -bulk_side "$side" -spheroid_s0 "$1" -pretreat_time "$time" -seed "$2" \
    -reconnect_threshold 0.02 -pretreat_reconnect_interval 10 -pretreat_record_interval 5 \
    -output "$out/s$1-seed$2.h5" > "$out/s$1-seed$2.log" 2>&1 || { echo "FAILED: s0 = $1, seed $2 (see $out/s$1-seed$2.log)"; return 0; }
}
export -f one_run
for ((k = 1; k <= seeds; ++k)); do
  for s0 in $s0_values; do echo "$s0 $k"; done
done | xargs -P "$workers" -L 1 bash -c 'one_run "$0" "$1" && echo "done: s0 = $0, seed $1"'
/usr/bin/python3 analysis/tissue_crossover.py "$out" "$out/tissue-crossover.png" | tee "$out/table.md"
