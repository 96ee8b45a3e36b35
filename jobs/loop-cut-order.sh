#!/usr/bin/env bash
# The loop cut's order against the cavities (docs/design/network.md, "The loop-cut construction"): the
# voided 1 x R4.77 control over M realisations with the loops found on the whole lattice before
# carving (lattice_first, the default: matched controls share every bond outside the cavity) and
# with the cavity carved first (cavities_first, as the authors' generator: a line through the
# cavity has an end and is not cut), runs to gamma = 0.015; then the tables of
# jobs/network-readings.sh, which pair the two orders by realisation.
# Usage: jobs/loop-cut-order.sh [M=16] [ranks=2]; resumable. Runs go to runs/readings/loop_cut/.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
m=${1:-16}
ranks=${2:-2}
run=${SPHEROFIBER_RUN:-build/app/spherofiber-run}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for order in lattice_first cavities_first; do
  out=runs/readings/loop_cut/voided-1xR4.77-$order
  mkdir -p "$out"
  mpiexec -n "$ranks" --oversubscribe "$run" -options_file options/intact.opts -options_file options/cavities-1xR4.77.opts \
    -options_file options/network-loop-cut.opts -network_loop_cut_order "$order" -shear_gamma_max 0.015 \
    -realizations "$m" -output "$out/voided.h5" -progress false >>"$out/voided.log" 2>&1
done
/usr/bin/python3 analysis/network_readings.py --runs runs/readings --json docs/reports/network-readings.json \
  --markdown docs/reports/network-readings.md --insert docs/design/network.md
