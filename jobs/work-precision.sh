#!/usr/bin/env bash
# Work-precision of one strain increment (solver study): from one stored state at gamma = 0.005,
# every solver relaxes the increment to gamma = 0.01; errors of the energy, sigma and G(0.01)
# and ||grad E|| against a reference (shifted Newton to 1e-10, or the most converged run), against
# wall time and iterations. Scenes (seed 1):
#   intact   the network, L = 16; start relaxed by shifted Newton to 1e-8 (certified minimum)
#   voided   one centred R = 4.77 cavity, L = 24 (the smallest box the cavity rules allow); same start
#   solid    1 x R4.77 solid-like active composite, L = 24; start by the paper's protocol (100 t0
#            pre-relaxation, 600 t0 pretreatment, contraction, the literal FIRE 2.0 at the paper's
#            criterion)
#   fluid8   8 x R3 fluid-like active composite, L = 32; same start protocol, but each stage of the
#            start ends after 5e4 FIRE iterations (its linkers keep turning over, so contraction
#            would go on to the 2e6 cap)
# In the composite increments the objective is fixed (-linker_active false -linker_renewal false:
# no contraction, renewal or reconnection), so every solver minimises the same function.
# fire-* is the literal FIRE 2.0 (global power test), fire-local-* FIRE with the per-node test.
# Every solve is capped (iterations, and a kill after LIMIT seconds); killed and failed runs are listed as such.
# Writes docs/reports/work-precision.md and docs/figures/work-precision.{png,pdf}. Resumable.
# Usage: [SCENES="intact voided solid fluid8"] [SOLVERS="fire-paper lmvm-1e-6 ..."] [LIMIT=900]
#        jobs/work-precision.sh [output-dir=runs/work-precision]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-runs/work-precision}
limit=${LIMIT:-900}
mkdir -p "$out"
composite="-options_file options/composite.opts -options_file options/linkers-active.opts"
fixed="-linker_active false -linker_renewal false"
newton_start="-options_file options/solver-snewton.opts -relax_certify"
# scene | scene options | options of the start run | options of every increment
scenes=(
  "intact|-options_file options/intact.opts -box_side 16|$newton_start|"
  "voided|-options_file options/intact.opts -box_side 24 -cavity_count 1 -cavity_radius 4.77|$newton_start|"
  "solid|$composite -options_file options/spheroid-solid.opts -options_file options/cavities-1xR4.77.opts -box_side 24|-tao_fire_local_power 0|$fixed"
  "fluid8|$composite -options_file options/spheroid-fluid.opts -options_file options/cavities-8xR3.opts -box_side 32|-tao_fire_local_power 0 -stage_max_iterations 50000|$fixed"
)
solvers=(
  "reference|-options_file options/solver-snewton.opts -tao_gatol 1e-10"
  "fire-paper|-tao_fire_local_power 0"
  "fire-1e-4|-tao_fire_local_power 0 -relax_criterion gradient -tao_gatol 1e-4 -tao_max_it 200000"
  "fire-1e-5|-tao_fire_local_power 0 -relax_criterion gradient -tao_gatol 1e-5 -tao_max_it 200000"
  "fire-1e-6|-tao_fire_local_power 0 -relax_criterion gradient -tao_gatol 1e-6 -tao_max_it 200000"
  "fire-local-paper|-tao_fire_local_power 1"
  "fire-local-1e-6|-tao_fire_local_power 1 -relax_criterion gradient -tao_gatol 1e-6 -tao_max_it 200000"
  "lmvm-1e-6|-relax_criterion gradient -tao_type lmvm -tao_gatol 1e-6 -tao_max_it 100000"
  "bncg-1e-6|-relax_criterion gradient -tao_type bncg -tao_gatol 1e-6 -tao_max_it 100000"
  "bqnls-1e-6|-relax_criterion gradient -tao_type bqnls -tao_gatol 1e-6 -tao_max_it 100000"
  "nls|-options_file options/solver-newton.opts"
  "bnls|-relax_criterion gradient -tao_type bnls -tao_gatol 1e-8 -tao_max_it 400"
  "ntr|-options_file options/solver-ntr.opts"
  "snewton-1e-6|-options_file options/solver-snewton.opts -tao_gatol 1e-6"
  "snewton-1e-8|-options_file options/solver-snewton.opts"
  "snewton-ls-1e-8|-options_file options/solver-snewton-ls.opts"
)
for s in "${scenes[@]}"; do
  IFS='|' read -r scene options start_options increment_options <<<"$s"
  [[ " ${SCENES:-intact voided solid fluid8} " == *" $scene "* ]] || continue
  start="$out/$scene-start.h5"
  # shellcheck disable=SC2086 # (a finished start is skipped, an unfinished one resumes)
  build/app/spherofiber-run $options -shear_gamma_max 0.005 $start_options -output "$start" >>"$out/$scene-start.log" 2>&1
  for v in "${solvers[@]}"; do
    IFS='|' read -r name solver_options <<<"$v"
    [ -z "${SOLVERS:-}" ] || [[ " $SOLVERS " == *" $name "* ]] || continue
    file="$out/$scene-$name.h5"
    [ -f "$file" ] || [ -f "$file.killed" ] || [ -f "$file.failed" ] && continue
    # The stored state, marked unfinished: the run resumes from it and relaxes one increment.
    /usr/bin/python3 - "$start" "$file.part" <<'PY'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    f.attrs["complete"] = 0
PY
    echo "== $scene $name"
    set +e
    # shellcheck disable=SC2086
    timeout -s KILL "$limit" build/app/spherofiber-run $options $increment_options -shear_gamma_max 0.01 $solver_options \
      -output "$file.part" >"$out/$scene-$name.log" 2>&1
    status=$?
    set -e
    if [ $status -eq 0 ]; then mv "$file.part" "$file"
    elif [ $status -eq 137 ]; then echo "$limit" >"$file.killed"; rm -f "$file.part"; echo "$scene $name killed after $limit s"
    else # the error message, for the table
      # PETSc's message: the last line between "Error Message" and "See https"
      awk '/Error Message/ {on = 1; next} /See https/ {if (on) exit} on {m = $0} END {print m}' "$out/$scene-$name.log" |
        sed 's/^\[0\]PETSC ERROR: //' >"$file.failed"
      [ -s "$file.failed" ] || tail -1 "$out/$scene-$name.log" >"$file.failed"
      rm -f "$file.part"; echo "$scene $name failed: see its log"
    fi
  done
done
/usr/bin/python3 analysis/work_precision.py "$out" docs/figures/work-precision.png >docs/reports/work-precision.md
cat docs/reports/work-precision.md
