#!/usr/bin/env bash
# Does a change of the kernels move the physics? Re-runs realisations 0 .. M-1 of one committed
# network-readings condition (default: the loop cut's 1 x R4.77 solid-like composites: voided,
# passive and active, gamma to 0.015, spheroids cut from a bulk tissue) with this tree's build and
# compares sigma(0) and G(0.01) with the committed summary docs/reports/network-readings.json,
# realisation by realisation: the paired differences and whether their mean is within its SE
# (analysis/kernel_recheck.py). Writes REPORT (default docs/reports/kernel-recheck.md).
# Usage: [M=4] [WORKERS=2] [STATE=solid] [REPORT=FILE] [BUILD=the revision SPHEROFIBER_RUN was built from] jobs/kernel-recheck.sh
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
m=${M:-4}
state=${STATE:-solid}
out=runs/kernel-recheck/1xR4.77-$state
tasks=$(for ((i = 0; i < m; ++i)); do echo "pair $i"; echo "voided $i"; done)
TASKS=$tasks NETWORK_OPTIONS="-options_file options/network-loop-cut.opts" OUT="$out" \
  jobs/composite.sh 1xR4.77 "$state" "$m" "${WORKERS:-2}" 0.015 -options_file options/spheroid-from-bulk.opts >/dev/null
/usr/bin/python3 analysis/kernel_recheck.py --runs "$out" --summary docs/reports/network-readings.json \
  --condition "loop_cut/1xR4.77-$state" --build "${BUILD:-$(git rev-parse --short HEAD)}" >"${REPORT:-docs/reports/kernel-recheck.md}"
cat "${REPORT:-docs/reports/kernel-recheck.md}"
