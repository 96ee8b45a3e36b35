#!/usr/bin/env bash
# Composite scenes against their matched controls (paper, Figs. "single spheroid response",
# radius and number scans): for one geometry and spheroid state, M realisations each of the
# voided control, the passive-linker composite and the active composite. The same realisation
# index gives the same network and cavities in all three (and in intact.opts). The active run
# starts from the passive run's pretreated state (-pretreated_from): the pretreatment (rest
# lengths fixed) is the same for both and is done once.
# Usage: jobs/composite.sh [geometry=1xR4.77] [state=solid] [M=4] [workers=2] [gamma_max=0.5] [extra options...]
#   geometry: 1xR3 1xR3.78 1xR4.77 1xR6 2xR3 4xR3 8xR3 (options/cavities-*.opts); state: solid | fluid
# Extra options go to every composite run, e.g. -linker_aim_length 0.1 (prestress scan) or
# -options_file options/linkers-slow2x.opts (contraction-protocol control).
# Environment: NETWORK_OPTIONS go to every run, the voided control included (a network reading,
# e.g. NETWORK_OPTIONS="-options_file options/network-cut-fibers.opts"); OUT replaces the
# output directory; TASKS, when set, replaces the task list ("pair i" and "voided i" lines, one
# per line; jobs/network-readings.sh passes the realisations its committed summary lacks).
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
out=${OUT:-runs/composite-$geometry-$state}
mkdir -p "$out"
export NETWORK_OPTIONS=${NETWORK_OPTIONS:-}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 run out geometry state gamma_max

# The -output (and -pretreated_from) argument that names condition $1, realisation $2 as
# $out/$1-rNNNN.h5: the program adds the suffix itself except for realisation 0 of a single run.
output_of() { if [ "$2" -eq 0 ]; then echo "$out/$1-r0000.h5"; else echo "$out/$1.h5"; fi; }
one_run() { # condition index
  # shellcheck disable=SC2206 # $NETWORK_OPTIONS is a list of options
  local common=(-options_file "options/cavities-$geometry.opts" $NETWORK_OPTIONS -first_realization "$2" -realizations 1
                -shear_gamma_max "$gamma_max" -output "$(output_of "$1" "$2")" -scene_name "$1-$geometry-$state")
  if [ "$1" = voided ]; then
    mpiexec -n 1 "$run" -options_file options/intact.opts "${common[@]}" >> "$out/$1-r$2.log" 2>&1
    return
  fi
  local from=()
  [ "$1" = active ] && from=(-pretreated_from "$(output_of passive "$2")")
  # shellcheck disable=SC2086 # $extra is a list of options
  mpiexec -n 1 "$run" -options_file options/composite.opts "${common[@]}" -options_file "options/spheroid-$state.opts" \
    -options_file "options/linkers-$1.opts" "${from[@]}" $extra >> "$out/$1-r$2.log" 2>&1
}
one_task() { # pair|voided index
  if [ "$1" = voided ]; then one_run voided "$2"; else one_run passive "$2" && one_run active "$2"; fi
}
export -f output_of one_run one_task
tasks() {
  if [ -n "${TASKS+set}" ]; then
    [ -z "$TASKS" ] || echo "$TASKS"
    return
  fi
  for ((i = 0; i < m; ++i)); do
    for task in pair voided; do echo "$task $i"; done
  done
}
tasks | xargs -P "$workers" -L 1 bash -c 'one_task "$0" "$1" && echo "done: $0 realisation $1"'
/usr/bin/python3 analysis/composite.py "$out"
