#!/usr/bin/env bash
# The network readings side by side (docs/design/network.md, "The readings compared"). For each reading:
#   intact     the intact network, M_INTACT realisations, runs to gamma = 0.015 (G(0.01) by the
#              paper's centred rule);
#   1xR4.77    the solid- and fluid-like 1 x R4.77 composites, voided, passive and active paired
#              by realisation (jobs/composite.sh), M realisations to gamma = 0.015;
#   tight      the same active states at gamma = 0 under a tight stage criterion (|dE_FB| < 1e-8
#              or 1e-6 relative, at most 2e5 FIRE iterations: the contraction creeps on far past
#              the paper's stop), from the passive runs' pretreated states where their files are
#              here (otherwise the run pretreats itself, with the same result), M_EXTRA realisations;
#   additivity 1 x R3 and 8 x R3 composites at gamma = 0 (sigma(0) for E_sigma(8)), M_EXTRA.
# Spheroids are cut from a relaxed bulk tissue (options/spheroid-from-bulk.opts), as the paper does.
# Then the summary docs/reports/network-readings.json and the report docs/reports/network-readings.md
# (analysis/network_readings.py).
# Usage: [M_INTACT=16] [M=8] [M_EXTRA=4] [WORKERS=2] [STATES="solid fluid"] [STAGES="intact 1xR4.77 tight additivity"] \
#          jobs/network-readings.sh [reading...]      readings (default all): literal paper_modulus loop_cut
# Resumable: realisations that the committed summary already holds are not run again (the run files
# may be gone with a replaced machine), nor are finished run files. Runs go to runs/readings/<reading>/.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
m_intact=${M_INTACT:-16}
m=${M:-8}
m_extra=${M_EXTRA:-4}
workers=${WORKERS:-2}
states=${STATES:-solid fluid}
stages=${STAGES:-intact 1xR4.77 tight additivity}
readings=("$@")
[ ${#readings[@]} -gt 0 ] || readings=(literal paper_modulus loop_cut)
export SPHEROFIBER_RUN=${SPHEROFIBER_RUN:-build/app/spherofiber-run}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

options_of() { # reading -> its options
  case "$1" in
    literal) echo "-options_file options/network-literal.opts" ;;
    paper_modulus) echo "-options_file options/network-paper-modulus.opts" ;;
    loop_cut) echo "-options_file options/network-loop-cut.opts" ;;
    *) echo "network-readings: unknown reading '$1' (literal, paper_modulus, loop_cut)" >&2; return 2 ;;
  esac
}
for reading in "${readings[@]}"; do options_of "$reading" >/dev/null; done
has_stage() { [[ " $stages " == *" $1 "* ]]; }
bulk=(-options_file options/spheroid-from-bulk.opts)
# As in jobs/composite.sh: the program appends -rNNNN itself except for realisation 0.
output_of() { if [ "$2" -eq 0 ]; then echo "$1-r0000.h5"; else echo "$1.h5"; fi; }
tight_active() { # realisation index; NET, OUT, STATE from the environment
  mkdir -p "$OUT/tight-1xR4.77-$STATE"
  local from=()
  [ -s "$OUT/1xR4.77-$STATE/passive-r$(printf %04d "$1").h5" ] && from=(-pretreated_from "$(output_of "$OUT/1xR4.77-$STATE/passive" "$1")")
  # shellcheck disable=SC2086 # $NET is a list of options
  mpiexec -n 1 "$SPHEROFIBER_RUN" -options_file options/composite.opts -options_file options/cavities-1xR4.77.opts $NET \
    -options_file "options/spheroid-$STATE.opts" -options_file options/linkers-active.opts -options_file options/spheroid-from-bulk.opts \
    -first_realization "$1" -realizations 1 -shear_gamma_max 0 -relax_energy_atol 1e-8 -relax_energy_rtol 1e-6 -stage_max_iterations 200000 \
    "${from[@]}" -output "$(output_of "$OUT/tight-1xR4.77-$STATE/active" "$1")" \
    -scene_name "tight-active-1xR4.77-$STATE" >>"$OUT/tight.log" 2>&1
}
export -f output_of tight_active

summary=docs/reports/network-readings.json
missing() { /usr/bin/python3 analysis/network_readings.py --json "$summary" --missing "$@"; } # reading group M
composite_stage() { # reading geometry state M gamma_max: the realisations the summary lacks
  local tasks
  tasks=$(missing "$1" "$2-$3" "$4")
  [ -n "$tasks" ] || return 0
  TASKS=$tasks NETWORK_OPTIONS="$net" OUT="$out/$2-$3" jobs/composite.sh "$2" "$3" "$4" "$workers" "$5" "${bulk[@]}" \
    >>"$out/composite.log" 2>&1
}

for reading in "${readings[@]}"; do
  out=runs/readings/$reading
  mkdir -p "$out"
  net=$(options_of "$reading")
  if has_stage intact && [ -n "$(missing "$reading" intact "$m_intact")" ]; then
    # shellcheck disable=SC2086 # the reading's options are a list
    mpiexec -n "$workers" --oversubscribe "$SPHEROFIBER_RUN" -options_file options/intact.opts $net \
      -shear_gamma_max 0.015 -realizations "$m_intact" -output "$out/intact.h5" -progress false >>"$out/intact.log" 2>&1
  fi
  for state in $states; do
    if has_stage 1xR4.77; then
      composite_stage "$reading" 1xR4.77 "$state" "$m" 0.015
    fi
    if has_stage tight; then
      todo=$(missing "$reading" "tight-1xR4.77-$state" "$m_extra" | cut -d' ' -f2)
      [ -z "$todo" ] || echo "$todo" | NET="$net" OUT="$out" STATE="$state" xargs -P "$workers" -I{} bash -c 'tight_active {}'
    fi
    if has_stage additivity; then
      for geometry in 1xR3 8xR3; do
        composite_stage "$reading" "$geometry" "$state" "$m_extra" 0
      done
    fi
  done
done
/usr/bin/python3 analysis/network_readings.py --runs runs/readings --json docs/reports/network-readings.json \
  --markdown docs/reports/network-readings.md --insert docs/design/network.md
