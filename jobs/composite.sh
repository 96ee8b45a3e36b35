#!/usr/bin/env bash
# Composite scenes against their matched controls (paper, Figs. "single spheroid response",
# radius and number scans): for one geometry and spheroid state, M realisations each of the
# voided control, the passive-linker composite and the active composite. The same realisation
# index gives the same network and cavities in all three (and in intact.opts).
# Usage: jobs/composite.sh [geometry=1xR4.77] [state=solid] [M=4] [workers=2] [gamma_max=0.5] [extra options...]
#   geometry: 1xR3 1xR3.78 1xR4.77 1xR6 2xR3 4xR3 8xR3 (options/cavities-*.opts); state: solid | fluid
# Extra options go to every composite run, e.g. -linker_aim_length 0.1 (prestress scan) or
# -options_file options/linkers-slow2x.opts (contraction-protocol control).
# Writes runs/composite-<geometry>-<state>/ (resumable: finished realisations are skipped) and
# prints the table of analysis/composite.py.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
geometry=${1:-1xR4.77}
state=${2:-solid}
m=${3:-4}
workers=${4:-2}
gamma_max=${5:-0.5}
shift $(($# < 5 ? $# : 5))
export extra="$*"
run=${SPHEROFIBER_RUN:-build/app/spherofiber-run}
out=runs/composite-$geometry-$state
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 run out geometry state gamma_max

one_run() { # condition index
  local output
  output=$(printf '%s/%s-r%04d.h5' "$out" "$1" "$2")
  local common=(-options_file "options/cavities-$geometry.opts" -first_realization "$2" -realizations 1
                -shear_gamma_max "$gamma_max" -output "$output" -scene_name "$1-$geometry-$state")
  if [ "$1" = voided ]; then
    mpiexec -n 1 "$run" -options_file options/intact.opts "${common[@]}" >> "$out/$1-r$2.log" 2>&1
  else
    # shellcheck disable=SC2086 # $extra is a list of options
    mpiexec -n 1 "$run" -options_file options/composite.opts "${common[@]}" -options_file "options/spheroid-$state.opts" \
      -options_file "options/linkers-$1.opts" $extra >> "$out/$1-r$2.log" 2>&1
  fi
}
export -f one_run
for ((i = 0; i < m; ++i)); do
  for condition in active passive voided; do echo "$condition $i"; done
done | xargs -P "$workers" -L 1 bash -c 'one_run "$0" "$1" && echo "done: $0 realisation $1"'
/usr/bin/python3 analysis/composite.py "$out"
