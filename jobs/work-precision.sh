#!/usr/bin/env bash
# Work-precision of one strain increment (solver study): from one stored, certified state at
# gamma = 0.005 (shifted Newton to 1e-8), every solver relaxes the increment to gamma = 0.01;
# errors of E_FB, sigma and ||grad E|| against a reference relaxed to 1e-10, against wall time
# and iterations. Scenes: the intact network (L = 16) and the voided one with a centred
# R = 4.77 cavity (L = 24, the smallest box the cavity rules allow), seed 1. Every solve is
# capped. Writes docs/work-precision.md and docs/figures/work-precision.png.
# Usage: jobs/work-precision.sh [output-dir=runs/work-precision]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-runs/work-precision}
mkdir -p "$out"
scenes=("intact|-box_side 16" "voided|-box_side 24 -cavity_count 1 -cavity_radius 4.77")
solvers=(
  "reference|-options_file options/solver-snewton.opts -tao_gatol 1e-10"
  "fire-paper|"
  "fire-1e-4|-relax_criterion gradient -tao_gatol 1e-4 -tao_max_it 200000"
  "fire-1e-5|-relax_criterion gradient -tao_gatol 1e-5 -tao_max_it 200000"
  "fire-1e-6|-relax_criterion gradient -tao_gatol 1e-6 -tao_max_it 200000"
  "lmvm-1e-6|-relax_criterion gradient -tao_type lmvm -tao_gatol 1e-6 -tao_max_it 100000"
  "bncg-1e-6|-relax_criterion gradient -tao_type bncg -tao_gatol 1e-6 -tao_max_it 100000"
  "bqnls-1e-6|-relax_criterion gradient -tao_type bqnls -tao_gatol 1e-6 -tao_max_it 100000"
  "nls|-options_file options/solver-newton.opts"
  "ntr|-options_file options/solver-ntr.opts"
  "snewton-1e-6|-options_file options/solver-snewton.opts -tao_gatol 1e-6"
  "snewton-1e-8|-options_file options/solver-snewton.opts"
  "snewton-ls-1e-8|-options_file options/solver-snewton-ls.opts"
)
for s in "${scenes[@]}"; do
  IFS='|' read -r scene geometry <<<"$s"
  start="$out/$scene-start.h5"
  # shellcheck disable=SC2086
  [ -f "$start" ] || build/app/spherofiber-run -options_file options/intact.opts $geometry -shear_gamma_max 0.005 \
    -options_file options/solver-snewton.opts -relax_certify -output "$start" >"$out/$scene-start.log" 2>&1
  for v in "${solvers[@]}"; do
    IFS='|' read -r name options <<<"$v"
    file="$out/$scene-$name.h5"
    [ -f "$file" ] && continue
    # The stored state, marked unfinished: the run resumes from it and relaxes one increment.
    /usr/bin/python3 - "$start" "$file.part" <<'PY'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    f.attrs["complete"] = 0
PY
    echo "== $scene $name"
    # shellcheck disable=SC2086
    build/app/spherofiber-run -options_file options/intact.opts $geometry -shear_gamma_max 0.01 $options \
      -output "$file.part" >"$out/$scene-$name.log" 2>&1 && mv "$file.part" "$file" || echo "$scene $name failed: see its log"
  done
done
/usr/bin/python3 analysis/work_precision.py "$out" docs/figures/work-precision.png >docs/work-precision.md
cat docs/work-precision.md
