#!/usr/bin/env bash
# Stability of the relaxation on stiff and extreme cases (solver study): each case with FIRE at
# the paper's criterion and with the shifted-Newton preset (gatol 1e-8). Network cases: the
# intact L = 16 network (seed 1) to gamma = 0.05, at most 2000 Newton iterations per increment.
# Composite cases: 1 x R4.77 solid-like active (seed 1) with 10 t0 of pre-relaxation and of
# pretreatment (shortened from 100 and 600 t0 to keep the job bounded), gamma to 0.01, at most
# 20 Newton iterations per solve (between-solves protocol) and 1e5 FIRE iterations per stage.
# Every run is bounded (iteration caps, timeout); the table says for each whether every state
# converged, the iterations and time, and where it failed, why (TAO reason, error message or
# timeout).
# Writes docs/reports/stability.md. Resumable: finished runs are skipped.
# Usage: [SOLVERS="fire snewton"] jobs/stability.sh [output-dir=runs/stability] [timeout-seconds=1800]
# Instances with the same output directory may run side by side (each case runs once).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
out=${1:-runs/stability}
limit=${2:-1800}
mkdir -p "$out"
net="-options_file options/intact.opts -box_side 16 -shear_gamma_max 0.05"
composite="-options_file options/composite.opts -options_file options/spheroid-solid.opts"
composite+=" -options_file options/linkers-active.opts -spheroid_prerelax_time 10 -pretreat_time 10 -shear_gamma_max 0.01"
composite+=" -stage_max_iterations 100000" # a stage whose linkers keep turning over ends with a reason
r477="-options_file options/cavities-1xR4.77.opts"
# case name | its options | the Newton preset's extra cap
cases=(
  "kb-1e-1|$net -network_kb 1e-1|"
  "kb-1e-3|$net -network_kb 1e-3|"
  "kb-1e-5|$net -network_kb 1e-5|"
  "kb-0|$net -network_kb 0|"
  "p-0.6|$net -network_p 0.6|"
  "p-1.0|$net -network_p 1.0|"
  "ks-1e3|$net -network_ks 1e3|"
  "dgamma-0.05|$net -shear_dgamma 0.05 -shear_gamma_max 0.1|"
  "gamma-max-1.0|$net -shear_gamma_max 1.0|"
  "composite-kv-1e3|$composite $r477 -spheroid_kv 1e3|-tao_max_it 20"
  "composite-aim-0.01|$composite $r477 -linker_aim_length 0.01|-tao_max_it 20"
  "composite-q-0.9|$composite $r477 -linker_q 0.9|-tao_max_it 20"
  "composite-s0-6.5|$composite $r477 -spheroid_s0 6.5|-tao_max_it 20"
  "composite-R6|$composite -options_file options/cavities-1xR6.opts|-tao_max_it 20"
  "composite-8xR3-packed|$composite -options_file options/cavities-8xR3-packed.opts|-tao_max_it 20"
)
for c in "${cases[@]}"; do
  IFS='|' read -r case options cap <<<"$c"
  for solver in ${SOLVERS:-fire snewton}; do
    name="$case-$solver"
    # finished, or being run by another instance of this job
    [ -f "$out/$name.status" ] || [ -f "$out/$name.lock" ] && continue
    touch "$out/$name.lock"
    preset=""
    [ "$solver" = snewton ] && preset="-options_file options/solver-snewton.opts $cap"
    echo "== $name"
    set +e
    # shellcheck disable=SC2086
    timeout -s KILL "$limit" build/app/spherofiber-run $options $preset -output "$out/$name.h5" -resume 0 \
      >"$out/$name.log" 2>&1
    echo $? >"$out/$name.status"
    rm -f "$out/$name.lock"
    set -e
  done
done
/usr/bin/python3 analysis/stability.py "$out" "$limit" >docs/reports/stability.md
cat docs/reports/stability.md
