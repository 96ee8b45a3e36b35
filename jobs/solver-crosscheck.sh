#!/usr/bin/env bash
# Cross-solver check on one intact network (seed 1) sheared to gamma = 0.1: two Newton-type
# runs (shifted Newton with ratio control and with a line search) converged to
# ||grad E|| <= 1e-8, FIRE at the paper's energy criterion and at gradient tolerances
# 1e-4 ... 1e-7 (capped at 2e5 iterations per step). Every relaxed state is certified
# (-relax_certify: lambda_min(H) > -eps) and kept (snapshots), so that where the Newton runs
# land in different minima the report shows that both are minima and how far apart they are.
# Writes docs/reports/solver-crosscheck.md. Resumable: finished runs are skipped.
# Usage: [BOX=16] jobs/solver-crosscheck.sh [output-dir=runs/crosscheck-L$BOX]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
box=${BOX:-16}
out=${1:-runs/crosscheck-L$box}
mkdir -p "$out"
strains=$(seq -s, 0.005 0.005 0.1)
run() { # name, options...
  local name=$1; shift
  echo "== $name"
  build/app/spherofiber-run -options_file options/intact.opts -box_side "$box" -shear_gamma_max 0.1 \
    -relax_certify -snapshot_strains "$strains" -output "$out/$name.h5" "$@" \
    >"$out/$name.log" 2>&1 || echo "run $name failed: see $out/$name.log"
}
run snewton -options_file options/solver-snewton.opts
run snewton-ls -options_file options/solver-snewton-ls.opts
run fire-paper
for tol in 1e-4 1e-5 1e-6 1e-7; do
  run "fire-gatol-$tol" -relax_criterion gradient -tao_gatol "$tol" -tao_max_it 200000
done
{
  echo "# Cross-solver check: intact network L = $box, seed 1, gamma to 0.1"
  echo
  echo "Regenerate with \`BOX=$box jobs/solver-crosscheck.sh\` (results in \`$out/\`)."
  echo
  /usr/bin/python3 analysis/solver_crosscheck.py "$out/snewton.h5" "$out/snewton-ls.h5" "$out"/fire-*.h5
} >docs/reports/solver-crosscheck.md
cat docs/reports/solver-crosscheck.md
