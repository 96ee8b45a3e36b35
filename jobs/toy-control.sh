#!/usr/bin/env bash
# Fixed-topology spring-network control (paper, supplementary figure "prestress-mediated
# stiffening in the toy model"): floppy (z_I = 4) and rigid (z_I ~ 8.3) inclusions, each with
# noncontractile and active permanent linkers, M paired realisations (the same realisation
# index gives the same network, inclusion sites and linker endpoints in all four conditions).
# Writes runs/toy-control/: one HDF5 file per run, logs, the summary and toy-control.png.
# Usage: jobs/toy-control.sh [M=3] [workers=2]; resumable (finished realisations are skipped).
# The 4M runs are queued realisation by realisation, so complete pairs appear first.
# FIRE uses options/solver-fire-toy.opts (dt_max 0.05; see there for what that changes).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
m=${1:-3}
workers=${2:-2}
run=${SPHEROFIBER_RUN:-build/app/spherofiber-run}
out=runs/toy-control
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 run out

one_run() { # scene index
  # A single realisation 0 would be written without the -r0000 suffix: name it explicitly.
  local output="$out/$1.h5"
  [ "$2" -eq 0 ] && output="$out/$1-r0000.h5"
  mpiexec -n 1 "$run" -options_file "options/$1.opts" -options_file options/solver-fire-toy.opts \
    -first_realization "$2" -realizations 1 -output "$output" >> "$out/$1-r$2.log" 2>&1
}
export -f one_run
for ((i = 0; i < m; ++i)); do
  for scene in toy-rigid-active toy-floppy-active toy-rigid-noncontractile toy-floppy-noncontractile; do
    echo "$scene $i"
  done
done | xargs -P "$workers" -L 1 bash -c 'one_run "$0" "$1" && echo "done: $0 realisation $1"'
/usr/bin/python3 analysis/toy_control.py "$out"
