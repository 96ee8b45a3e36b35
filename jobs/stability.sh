#!/usr/bin/env bash
# Stability of the relaxation on stiff and extreme fiber-network cases (issue: solver study):
# each case on the intact L = 16 network (seed 1) with FIRE at the paper's criterion and with
# the shifted-Newton preset (gatol 1e-8, at most 2000 iterations per increment). Every run is
# bounded (timeout, iteration caps); the table says for each whether every increment converged,
# the iterations and time, and where it failed, why (TAO reason, error message or timeout).
# Writes docs/stability.md. Resumable: finished runs are skipped.
# Usage: jobs/stability.sh [output-dir=runs/stability] [timeout-seconds=1800]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-runs/stability}
limit=${2:-1800}
mkdir -p "$out"
# case name and its options (on top of intact.opts -box_side 16 -shear_gamma_max 0.05)
cases=(
  "kb-1e-1|-network_kb 1e-1"
  "kb-1e-3|-network_kb 1e-3"
  "kb-1e-5|-network_kb 1e-5"
  "kb-0|-network_kb 0"
  "p-0.6|-network_p 0.6"
  "p-1.0|-network_p 1.0"
  "ks-1e3|-network_ks 1e3"
  "dgamma-0.05|-shear_dgamma 0.05 -shear_gamma_max 0.1"
  "gamma-max-1.0|-shear_gamma_max 1.0"
)
solvers=("fire|" "snewton|-options_file options/solver-snewton.opts")
for c in "${cases[@]}"; do
  for s in "${solvers[@]}"; do
    name="${c%%|*}-${s%%|*}"
    [ -f "$out/$name.status" ] && continue
    echo "== $name"
    set +e
    # shellcheck disable=SC2086
    timeout -s KILL "$limit" build/app/spherofiber-run -options_file options/intact.opts -box_side 16 -shear_gamma_max 0.05 \
      ${c#*|} ${s#*|} -output "$out/$name.h5" -resume 0 >"$out/$name.log" 2>&1
    echo $? >"$out/$name.status"
    set -e
  done
done
/usr/bin/python3 analysis/stability.py "$out" "$limit" >docs/stability.md
cat docs/stability.md
