#!/usr/bin/env bash
# Cross-solver check on one intact network (seed 1) sheared to gamma = 0.1: two Newton-type
# presets converged to ||grad E|| <= 1e-8, FIRE at the paper's energy criterion and at
# gradient tolerances 1e-4 ... 1e-6 (capped at 2e5 iterations per step). Writes
# docs/solver-crosscheck.md. Resumable: finished runs are skipped.
# Usage: jobs/solver-crosscheck.sh [output-dir=runs/crosscheck]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-runs/crosscheck}
mkdir -p "$out"
run() { # name, options...
  local name=$1; shift
  echo "== $name"
  build/app/spherofiber-run -options_file options/intact.opts -shear_gamma_max 0.1 -output "$out/$name.h5" "$@" \
    >"$out/$name.log" 2>&1 || echo "run $name failed: see $out/$name.log"
}
run newton -options_file options/solver-newton.opts
run ntr -options_file options/solver-ntr.opts
run fire-paper
for tol in 1e-4 1e-5 1e-6; do
  run "fire-gatol-$tol" -relax_criterion gradient -tao_gatol "$tol" -tao_max_it 200000
done
{
  echo "# Cross-solver check: intact network, seed 1, gamma to 0.1"
  echo
  echo "Regenerate with \`jobs/solver-crosscheck.sh\` (results in \`$out/\`)."
  echo
  /usr/bin/python3 analysis/solver_crosscheck.py "$out/newton.h5" "$out/ntr.h5" "$out"/fire-*.h5
} >docs/solver-crosscheck.md
cat docs/solver-crosscheck.md
