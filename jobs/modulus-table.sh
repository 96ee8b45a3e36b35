#!/usr/bin/env bash
# G(gamma) of the intact and voided (one cavity, R = 4.77) networks over M seeds, mean +- SE,
# at gamma = 0.01, 0.05, 0.1, 0.5 (paper protocol: FIRE, energy criterion, dgamma = 0.005).
# Usage: jobs/modulus-table.sh [M=5] [ranks=2]; resumable (finished realisations are skipped).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
m=${1:-5}
ranks=${2:-2}
out=runs/modulus-table
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for scene in intact voided-1xR4.77; do
  mpiexec -n "$ranks" --oversubscribe build/app/spherofiber-run -options_file "options/$scene.opts" \
    -realizations "$m" -output "$out/$scene.h5" | tee -a "$out/$scene.log"
done
/usr/bin/python3 analysis/modulus_table.py intact="$out/intact-r*.h5" voided-1xR4.77="$out/voided-1xR4.77-r*.h5"
